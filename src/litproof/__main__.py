"""Allow ``python -m litproof``."""

from .cli import main

raise SystemExit(main())
