"""``python -m yumi_pin``: the ``yumi-pin`` command line."""

from yumi_pin.cli import main

raise SystemExit(main())
