"""RigForge: auto-rigging, IK and motion retargeting for humanoid characters.

Load a character or a motion file, rig a static mesh, solve IK, match skeletons, retarget motion and measure
the results, from Python. Lengths are metres, +Y up, characters face +Z; rotations are unit quaternions stored
x, y, z, w. Mesh attributes are numpy views of the library's memory; errors raise rigforge.Error subclasses
carrying .code, .file, .location and .message; repairs and assumptions are issued as rigforge.Warning.

See docs/PYTHON.md for a worked example.
"""

from ._rigforge import *  # noqa: F401,F403
from ._rigforge import __version__  # noqa: F401

# Classes and errors print as rigforge.X (they are defined in the extension rigforge._rigforge).
for _value in list(globals().values()):
    if isinstance(_value, type) and _value.__module__ == "rigforge._rigforge":
        _value.__module__ = "rigforge"
del _value
