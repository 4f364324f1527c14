import sys

from mjroll.cli import main

sys.exit(main())
