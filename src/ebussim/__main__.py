import sys

from ebussim.cli import entry

sys.exit(entry())
