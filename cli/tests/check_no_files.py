"""Fails when one of the files given exists: a failed run must not leave a result behind."""
import os
import sys

left = [f for f in sys.argv[1:] if os.path.exists(f)]
assert not left, "files written although the run failed: %s" % left
