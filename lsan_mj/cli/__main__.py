"""``python -m lsan_mj.cli``: the ``lsan`` command."""

import sys

from lsan_mj.cli.entry import main

sys.exit(main())
