#!/usr/bin/env python3
"""Runs pytest on the folder given; exits 77 (ctest: skipped) with a message where pytest or
numpy is not installed."""
import sys

try:
    import numpy  # noqa: F401
    import pytest
except ImportError as e:
    print(f"python tests: skipped: {e}")
    sys.exit(77)

sys.exit(pytest.main(["-q", "-p", "no:cacheprovider", sys.argv[1]]))
