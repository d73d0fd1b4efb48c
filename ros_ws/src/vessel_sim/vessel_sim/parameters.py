"""Parameters: the one error a bad value raises and the one validator that reads values.

`ParameterError('<prefix>.<key>', value, allowed)` names the parameter, its value and the allowed
range. Values are read through `ParamReader`, so a bad one raises it; keys nobody asked for are
reported by `finish()` (a typo such as `dropuot` must not be silently ignored). Used for the
models' parameters (VesselModel.param), the environment and its waves, the scenario's world and
vessel keys, sensor entries, command timelines, campaign specs, controller parameters in the
library loop, and (nodes/common.py, `NodeParams`) ROS parameters. No ROS import and no import of
the rest of the package, so every module may import it.
"""
import math

import numpy as np


class ParameterError(ValueError):
    """An invalid parameter: the message names the parameter, its value and the allowed range."""

    def __init__(self, name, value, allowed):
        self.name, self.value, self.allowed = name, value, allowed
        super().__init__(f"invalid parameter '{name}' = {value!r}: allowed {allowed}")


class ParamReader:
    """Typed, range-checked access to `mapping` (keys as the user writes them, under `prefix`).
    Subclasses change where values come from by overriding `_lookup`."""

    def __init__(self, mapping, prefix=''):
        if mapping is None:
            mapping = {}
        if not isinstance(mapping, dict):
            raise ParameterError(prefix, mapping, 'a mapping of keys to values')
        self._m = mapping
        self.prefix = prefix
        self._known = set()

    def name(self, key):
        return f'{self.prefix}.{key}' if self.prefix else str(key)

    def _lookup(self, key, default):
        """(given, value): the value of `key`, or `default` when it is not given."""
        self._known.add(key)
        return (True, self._m[key]) if key in self._m else (False, default)

    def has(self, key):
        self._known.add(key)
        return key in self._m

    def raw(self, key, default=None):
        return self._lookup(key, default)[1]

    def number(self, key, default=None, low=None, high=None, low_open=False, high_open=False):
        """A finite number in [low, high] (open ends on request); `default` None = required."""
        allowed = _range_text(low, high, low_open, high_open)
        given, v = self._lookup(key, default)
        if not given:
            if default is None:
                raise ParameterError(self.name(key), None, allowed + ' (missing)')
            return float(default)
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise ParameterError(self.name(key), v, allowed)
        if low is not None and (v < low or (low_open and v == low)):
            raise ParameterError(self.name(key), v, allowed)
        if high is not None and (v > high or (high_open and v == high)):
            raise ParameterError(self.name(key), v, allowed)
        return float(v)

    def integer(self, key, default, low=None, high=None):
        v = self._lookup(key, default)[1]
        ok = isinstance(v, int) and not isinstance(v, bool) and \
            (low is None or v >= low) and (high is None or v <= high)
        if not ok:
            raise ParameterError(self.name(key), v, 'an integer ' + _range_text(low, high, False,
                                                                                False))
        return v

    def optional_number(self, key, **limits):
        """Like `number`, None when the key is absent."""
        return self.number(key, **limits) if self.has(key) else None

    def choice(self, key, options, default):
        v = self._lookup(key, default)[1]
        if v not in options:
            raise ParameterError(self.name(key), v, 'one of ' + ', '.join(map(str, options)))
        return v

    def string(self, key, default):
        v = self._lookup(key, default)[1]
        if not isinstance(v, str) or not v.strip():
            raise ParameterError(self.name(key), v, 'a non-empty string')
        return v

    def text(self, key, default=''):
        """A string, possibly empty."""
        v = self._lookup(key, default)[1]
        if not isinstance(v, str):
            raise ParameterError(self.name(key), v, 'a string')
        return v

    def flag(self, key, default):
        v = self._lookup(key, default)[1]
        if not isinstance(v, bool):
            raise ParameterError(self.name(key), v, 'true or false')
        return v

    def vector(self, key, size, default):
        """A list of `size` finite numbers (None: any length) as a float array."""
        v = self._lookup(key, default)[1]
        ok = isinstance(v, (list, tuple)) and (size is None or len(v) == size) and all(
            isinstance(e, (int, float)) and not isinstance(e, bool) and math.isfinite(e) for e in v)
        if not ok:
            what = f'{size} ' if size is not None else ''
            raise ParameterError(self.name(key), v, f'a list of {what}finite numbers')
        return np.array(v, dtype=float)

    def section(self, key):
        """A reader for a nested mapping, or None when the key is absent (or null)."""
        v = self._lookup(key, None)[1]
        if v is None:
            return None
        return ParamReader(v, self.name(key))

    def by_prefix(self, prefix):
        """{rest: value} of the flat keys `prefix.rest` (dotted overrides such as model.*)."""
        out = {}
        for key in list(self._m):
            if isinstance(key, str) and key.startswith(prefix + '.'):
                self._known.add(key)
                out[key[len(prefix) + 1:]] = self._m[key]
        return out

    def unknown(self):
        return sorted(set(self._m) - self._known, key=str)

    def finish(self):
        unknown = self.unknown()
        if unknown:
            raise ParameterError(self.name(unknown[0]), self._m[unknown[0]],
                                 'a known key: ' + ', '.join(sorted(map(str, self._known))))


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
