import sys

from vita_e.cli import main

sys.exit(main())
