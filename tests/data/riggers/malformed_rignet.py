#!/usr/bin/env python3
"""A rigger that writes a broken rig file (a joints line with two coordinates), for the error tests."""
import sys

with open(sys.argv[2], "w") as out:
    out.write("joints hips 0.0 1.0 0.0\njoints spine 0.0 1.5\nroot hips\n")
