"""What the manual's checks (tests/docs/*.py) share: how they fail and how they are called."""
import sys


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def main_with_arguments(main, usage, count):
    """Exits with main(*arguments) of the command line, or prints usage and exits 2 unless it has count of them."""
    if len(sys.argv) != count + 1:
        print(usage)
        sys.exit(2)
    sys.exit(main(*sys.argv[1:]))
