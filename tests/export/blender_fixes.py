# Two fixes Debian 12's Blender 3.4.1 needs inside its own process (never on disk):
#  - its BVH importer opens files with mode 'rU', which Python 3.11 rejects: the module gets an
#    open() that drops the 'U';
#  - its glTF mesh importer uses numpy.bool, which numpy 1.24 removed.
# Import this module first in every script run by `blender -b --factory-startup --python`.
import builtins

import numpy

if not hasattr(numpy, "bool"):
    numpy.bool = bool


def _open_without_u(file, mode="r", *args, **kwargs):
    return builtins.open(file, mode.replace("U", ""), *args, **kwargs)


def patch_bvh_importer():
    import io_anim_bvh.import_bvh as import_bvh

    import_bvh.open = _open_without_u


patch_bvh_importer()
