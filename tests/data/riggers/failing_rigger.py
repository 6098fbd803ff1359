#!/usr/bin/env python3
"""A rigger that fails the way real tools do: a message on stderr and a non-zero exit status."""
import sys

sys.stderr.write("RuntimeError: CUDA out of memory\n")
sys.exit(3)
