"""`python -m ridesim` is the `ridesim` command."""
from ridesim.cli import main

raise SystemExit(main())
