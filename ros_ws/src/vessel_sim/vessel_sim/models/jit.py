"""numba set-up for the models' compiled equations.

Each model's equations (`rates`) and its RK4 step are numba-compiled functions: a
Simulation.step costs 8-14 us instead of the 85-300 us of numpy on arrays of 16 elements
(scalar Python would not reach 5x: the interpreter's cost per operation stays); their small
matrix products are written out (models/products.py), as BLAS calls cost more than the
arithmetic. Only this module and the model modules import numba (about 0.25 s per process with
a warm cache; the sensors' noise through models/products.py); controllers import
`models.equations` and `parameters`, which do not.

Compiled code is cached on disk (numba's `cache=True`), in the first of these directories that is
writable, chosen when a function is first cached (the locators below; nothing is set at import):
- `NUMBA_CACHE_DIR` if the environment sets it;
- `__pycache__` beside the source files (the default; gitignored);
- otherwise (a read-only install) `$XDG_CACHE_HOME/vessel_sim/numba` (default
  `~/.cache/vessel_sim/numba`), or a directory in the system temporary directory when the home
  directory is not writable either. Without these, numba raises "no locator available" when it
  finds no writable cache directory.
numba's own check only compares the source file of the function it compiled; a change in a helper
in another file would leave a stale compiled caller. The stamp used here is a hash of every file
of the `models` and `environment` packages, so any change there recompiles everything once.
`scripts/setup` compiles the kernels after each build (models/warm.py), so runs start warm.
"""
import glob
import hashlib
import os
import tempfile

import numba
from numba.core import caching
from numba.extending import register_jitable

from ..environment import kernels
from . import equations

_PACKAGE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

_digest = None


def _sources_digest():
    """sha256 over the files whose code the kernels compile (models/, environment/)."""
    global _digest
    if _digest is None:
        h = hashlib.sha256()
        for path in sorted(glob.glob(os.path.join(_PACKAGE, 'models', '*.py'))
                           + glob.glob(os.path.join(_PACKAGE, 'environment', '*.py'))):
            with open(path, 'rb') as f:
                h.update(os.path.basename(path).encode() + b'\0' + f.read())
        _digest = h.hexdigest()
    return _digest


class _PackageStamp:
    def get_source_stamp(self):
        return _sources_digest()


class _UserProvided(_PackageStamp, caching.UserProvidedCacheLocator):
    pass


class _InTree(_PackageStamp, caching.InTreeCacheLocator):
    pass


class _UnderDirectory(_PackageStamp, caching.UserWideCacheLocator):
    """A cache under `directory()`, laid out as numba lays out NUMBA_CACHE_DIR."""

    @staticmethod
    def directory():
        raise NotImplementedError

    def __init__(self, py_func, py_file):
        super().__init__(py_func, py_file)
        self._cache_path = os.path.join(self.directory(), self.get_suitable_cache_subpath(py_file))


class _UserCache(_UnderDirectory):
    @staticmethod
    def directory():
        user = os.environ.get('XDG_CACHE_HOME') or os.path.join(os.path.expanduser('~'), '.cache')
        return os.path.join(user, 'vessel_sim', 'numba')


class _TemporaryCache(_UnderDirectory):
    @staticmethod
    def directory():
        return os.path.join(tempfile.gettempdir(), f'vessel_sim-numba-{os.getuid()}')


class _CacheImpl(caching.CompileResultCacheImpl):
    _locator_classes = [_UserProvided, _InTree, _UserCache, _TemporaryCache]


class _Cache(caching.FunctionCache):
    _impl_class = _CacheImpl


def njit(fn):
    """numba.njit(cache=True) with the package-wide stamp above. error_model='numpy': a division
    by zero gives inf/nan as numpy arrays do (no per-division check); the simulation stops on a
    non-finite state."""
    dispatcher = numba.njit(error_model='numpy')(fn)
    dispatcher._cache = _Cache(dispatcher.py_func)   # what cache=True does, with our stamp
    return dispatcher


# Shared helpers, plain Python functions that compiled code may call too (one implementation
# each; Python callers keep calling them directly). The waves also get a compiled entry point
# for Python callers (WaveField), whose loops would be slow in Python.
for _helper in (equations.rotation_ned_from_body, equations.euler_rate_matrix,
                equations.first_order_rate_limited, kernels.current_ned_at):
    register_jitable(_helper)
wave_points = njit(kernels.sample_points)
