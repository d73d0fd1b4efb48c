"""Validation of actuator commands before they reach a model. No ROS imports.

A command is a set of named values for a model's `command_fields`. Non-finite values reject the
whole command (the previous one stays in force); values beyond a field's range are clamped; a
wrong array length is rejected. Each outcome is returned as text for /diagnostics.
"""
import numpy as np


class CommandRejected(ValueError):
    pass


def check_command(fields, values):
    """Validate {field: value or sequence} against {field: CommandField}.

    Returns (accepted {field: np.ndarray}, clamp notes [str]); raises CommandRejected."""
    accepted, notes = {}, []
    for name, value in values.items():
        spec = fields[name]
        arr = np.atleast_1d(np.asarray(value, dtype=float))
        if arr.shape != (spec.size,):
            raise CommandRejected(f"'{name}' has {arr.size} values, the vessel has {spec.size}")
        if not np.all(np.isfinite(arr)):
            raise CommandRejected(f"'{name}' is not finite: {arr.tolist()}")
        if spec.integer:
            if (not np.all(arr == np.round(arr))
                    or np.any(arr < spec.low) or np.any(arr > spec.high)):
                raise CommandRejected(f"'{name}' = {arr.tolist()} is not an integer in "
                                      f"[{spec.low:g}, {spec.high:g}]")
        clipped = np.clip(arr, spec.low, spec.high)
        if np.any(clipped != arr):
            notes.append(f"'{name}' = {_fmt(arr)} clamped to [{spec.low:g}, {spec.high:g}]")
        accepted[name] = clipped
    return accepted, notes


def _fmt(arr):
    return f'{arr[0]:g}' if arr.size == 1 else '[' + ', '.join(f'{v:g}' for v in arr) + ']'
