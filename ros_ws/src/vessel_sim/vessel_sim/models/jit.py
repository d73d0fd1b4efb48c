"""numba set-up for the models' compiled equations.

Each model's equations (`rates`) and its RK4 step are numba-compiled functions: a
Simulation.step costs 8-14 us instead of the 85-300 us of numpy on arrays of 16 elements
(scalar Python would not reach 5x: the interpreter's cost per operation stays); their small
matrix products are written out (models/products.py), as BLAS calls cost more than the
arithmetic. Only this module and the model modules import numba (about 0.25 s per process with
a warm cache; the sensors' noise through models/products.py); controllers import `models.base`,
which does not.

Compiled code is cached on disk (numba's `cache=True`), in this order:
- `NUMBA_CACHE_DIR` if the environment sets it;
- `__pycache__` beside the source files (the default; gitignored), when writable;
- otherwise (a read-only install) NUMBA_CACHE_DIR is set here, before numba is imported, to
  `$XDG_CACHE_HOME/vessel_sim/numba` (default `~/.cache/vessel_sim/numba`), or to a directory in
  the system temporary directory when the home directory is not writable either. Without this,
  numba raises "no locator available" when it finds no writable cache directory.
numba's own check only compares the source file of the function it compiled; a change in a helper
in another file would leave a stale compiled caller. The stamp used here is a hash of every file
of the `models` and `environment` packages, so any change there recompiles everything once.
`scripts/setup` compiles the kernels after each build (`warm()`), so runs start warm.
"""
import glob
import hashlib
import os
import tempfile

_HERE = os.path.dirname(os.path.abspath(__file__))
_PACKAGE = os.path.dirname(_HERE)


def _writable(path):
    try:
        os.makedirs(path, exist_ok=True)
        tempfile.TemporaryFile(dir=path).close()
        return True
    except OSError:
        return False


if 'NUMBA_CACHE_DIR' not in os.environ and not _writable(os.path.join(_HERE, '__pycache__')):
    _user = os.environ.get('XDG_CACHE_HOME') or os.path.join(os.path.expanduser('~'), '.cache')
    for _dir in (os.path.join(_user, 'vessel_sim', 'numba'),
                 os.path.join(tempfile.gettempdir(), f'vessel_sim-numba-{os.getuid()}')):
        if _writable(_dir):
            os.environ['NUMBA_CACHE_DIR'] = _dir
            break

import numba  # noqa: E402  (after the cache directory is chosen)
from numba.core import caching  # noqa: E402
from numba.extending import register_jitable  # noqa: E402

from ..environment import waves, world  # noqa: E402
from . import base  # noqa: E402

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


class _UserWide(_PackageStamp, caching.UserWideCacheLocator):
    pass


class _CacheImpl(caching.CompileResultCacheImpl):
    _locator_classes = [_UserProvided, _InTree, _UserWide]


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
for _helper in (base.rotation_ned_from_body, base.euler_rate_matrix,
                base.first_order_rate_limited, world.current_ned_at, waves.sample_points):
    register_jitable(_helper)
wave_points = njit(waves.sample_points)


def warm():
    """Compile (or load) every model's kernels, on the paths a run takes: scripts/setup runs
    this after a build."""
    from ..simulation import Simulation
    for path in glob.glob(os.path.join(_PACKAGE, '*', '__pycache__', '*.nb[ci]')):
        os.remove(path)          # entries of functions since changed or moved
    from ..registry import vessels
    for vessel, manifest in vessels().items():     # each in its manifest's warm-up conditions
        sim = Simulation.from_config(vessel, initial=manifest.warm.get('initial'),
                                     environment=manifest.warm.get('environment'))
        for _ in range(2):
            sim.sample_sensors()
            sim.step()
        sim.model.derivatives(sim.t, sim.x, sim.cmd, sim.env)
        sim.model.actuator_state(sim.x, sim.cmd)
        sim.model.events(sim.t, sim.x, sim.env)
