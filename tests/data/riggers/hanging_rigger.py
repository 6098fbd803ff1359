#!/usr/bin/env python3
"""A rigger that never finishes, for the time-limit test."""
import time

while True:
    time.sleep(60)
