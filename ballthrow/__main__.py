"""`python -m ballthrow ...` is the `ballthrow` command."""

import sys

from .cli import main

sys.exit(main())
