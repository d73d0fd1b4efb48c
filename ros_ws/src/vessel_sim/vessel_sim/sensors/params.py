"""Checked reading of one sensor's configuration, and the per-sensor random generators.

Every value a sensor reads goes through `ParamReader`, so a bad or unknown key raises
`ParameterError('sensors.<name>.<key>', value, allowed)`; keys nobody asked for are reported by
`finish()` (a typo such as `dropuot` must not be silently ignored).
"""
import hashlib
import math

import numpy as np

from ..models.base import ParameterError


def derive_rng(seed, *names):
    """A generator that depends only on the seed and the names (sensor, channel), so adding a
    sensor or a noise term never changes another's random stream."""
    words = [int(seed)]
    for n in names:
        digest = hashlib.sha256(str(n).encode()).digest()
        words.extend(int.from_bytes(digest[i:i + 4], 'little') for i in range(0, 16, 4))
    return np.random.default_rng(np.random.SeedSequence(words))


class ParamReader:
    def __init__(self, mapping, prefix):
        if mapping is None:
            mapping = {}
        if not isinstance(mapping, dict):
            raise ParameterError(prefix, mapping, 'a mapping of keys to values')
        self._m = mapping
        self.prefix = prefix
        self._known = set()

    def name(self, key):
        return f'{self.prefix}.{key}'

    def has(self, key):
        self._known.add(key)
        return key in self._m

    def raw(self, key, default=None):
        self._known.add(key)
        return self._m.get(key, default)

    def number(self, key, default=None, low=None, high=None, low_open=False, high_open=False):
        """A finite number in [low, high] (open ends on request); `default` None = required."""
        self._known.add(key)
        allowed = _range_text(low, high, low_open, high_open)
        if key not in self._m:
            if default is None:
                raise ParameterError(self.name(key), None, allowed + ' (missing)')
            return float(default)
        v = self._m[key]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise ParameterError(self.name(key), v, allowed)
        if low is not None and (v < low or (low_open and v == low)):
            raise ParameterError(self.name(key), v, allowed)
        if high is not None and (v > high or (high_open and v == high)):
            raise ParameterError(self.name(key), v, allowed)
        return float(v)

    def optional_number(self, key, **limits):
        """Like `number`, None when the key is absent."""
        return self.number(key, **limits) if self.has(key) else None

    def choice(self, key, options, default):
        self._known.add(key)
        v = self._m.get(key, default)
        if v not in options:
            raise ParameterError(self.name(key), v, 'one of ' + ', '.join(map(str, options)))
        return v

    def string(self, key, default):
        self._known.add(key)
        v = self._m.get(key, default)
        if not isinstance(v, str) or not v:
            raise ParameterError(self.name(key), v, 'a non-empty string')
        return v

    def flag(self, key, default):
        self._known.add(key)
        v = self._m.get(key, default)
        if not isinstance(v, bool):
            raise ParameterError(self.name(key), v, 'true or false')
        return v

    def vector(self, key, size, default):
        self._known.add(key)
        v = self._m.get(key, default)
        ok = isinstance(v, (list, tuple)) and len(v) == size and all(
            isinstance(e, (int, float)) and not isinstance(e, bool) and math.isfinite(e) for e in v)
        if not ok:
            raise ParameterError(self.name(key), v, f'a list of {size} finite numbers')
        return np.array(v, dtype=float)

    def section(self, key):
        """A reader for a nested mapping, or None when the key is absent (or null)."""
        self._known.add(key)
        if self._m.get(key) is None:
            return None
        return ParamReader(self._m[key], self.name(key))

    def finish(self):
        unknown = sorted(set(self._m) - self._known, key=str)
        if unknown:
            raise ParameterError(self.name(unknown[0]), self._m[unknown[0]],
                                 'a known key: ' + ', '.join(sorted(self._known)))


def _range_text(low, high, low_open, high_open):
    lo = '(' if low_open else '['
    hi = ')' if high_open else ']'
    if low is not None and high is not None:
        return f'{lo}{low}, {high}{hi}'
    if low is not None:
        return f'> {low}' if low_open else f'>= {low}'
    if high is not None:
        return f'< {high}' if high_open else f'<= {high}'
    return 'a finite number'
