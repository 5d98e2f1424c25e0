"""A meshcat server in this process, bound to the loopback interface, and clients of it."""

from __future__ import annotations

import asyncio
import contextlib
import io
import threading
import warnings

from yumi_pin.errors import ToolError

with warnings.catch_warnings():  # pyzmq's DeprecationWarning on meshcat's import (meshcat 0.3.2)
    warnings.simplefilter("ignore", DeprecationWarning)
    import meshcat
    from meshcat.servers.zmqserver import ZMQWebSocketBridge
    from meshcat.visualizer import ViewerWindow

__all__ = ["MeshcatServer"]


class _Window(ViewerWindow):
    """meshcat's client window for a server whose URLs are known: it connects once (meshcat's own
    leaves a socket open when it asks the server for its URL) and prints nothing."""

    def __init__(self, zmq_url: str, web_url: str) -> None:
        self.server_proc = None
        self.zmq_url, self.web_url = zmq_url, web_url
        self.connect_zmq()


class _Bridge(ZMQWebSocketBridge):
    """meshcat's server, with its web server bound to ``host`` only (meshcat 0.3.2 binds the web
    port on every interface and uses ``host`` for the ZeroMQ socket and the printed URL only)."""

    def make_app(self):
        app = super().make_app()
        listen, host = app.listen, self.host
        app.listen = lambda port, **kwargs: listen(port, address=host, **kwargs)
        return app


class MeshcatServer:
    """A meshcat server in this process (a ``ZMQWebSocketBridge`` on a thread of its own), so that
    none outlives the program. ``web_url`` is the page to open, ``zmq_url`` what clients connect to.
    Use as a context manager, or call :meth:`close`.
    """

    def __init__(self, host: str = "127.0.0.1", port: int | None = None) -> None:
        ready = threading.Event()
        box: dict = {}

        def serve() -> None:
            asyncio.set_event_loop(asyncio.new_event_loop())
            try:
                with contextlib.redirect_stderr(io.StringIO()):  # "Port in use, trying another"
                    box["bridge"] = _Bridge(host=host, port=port)
            except Exception as exc:  # reported to the caller below
                box["error"] = exc
                ready.set()
                return
            ready.set()
            box["bridge"].ioloop.start()
            box["bridge"].zmq_socket.close(linger=0)
            box["bridge"].ioloop.close(all_fds=True)

        self._thread = threading.Thread(target=serve, name="meshcat-server", daemon=True)
        self._thread.start()
        ready.wait()
        if "error" in box:
            raise ToolError(f"could not start a meshcat server: {box['error']}")
        self._bridge = box["bridge"]
        self._clients: list = []
        self.zmq_url: str = self._bridge.zmq_url
        self.web_url: str = self._bridge.web_url

    def visualizer(self):
        """A new ``meshcat.Visualizer`` connected to this server."""
        vis = meshcat.Visualizer(window=_Window(self.zmq_url, self.web_url))
        self._clients.append(vis)
        return vis

    def close(self) -> None:
        """Stop the server and release its ports."""
        for vis in self._clients:
            vis.window.zmq_socket.close(linger=0)
        self._clients.clear()
        if self._thread.is_alive():
            self._bridge.ioloop.add_callback(self._bridge.ioloop.stop)
            self._thread.join(timeout=10)

    def __enter__(self) -> MeshcatServer:
        return self

    def __exit__(self, *exc) -> None:
        self.close()
