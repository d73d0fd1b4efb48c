"""The per-sensor random generators (a sensor's entry is read with vessel_sim.parameters)."""
import hashlib
import numpy as np


def derive_rng(seed, *names):
    """A generator that depends only on the seed and the names (sensor, channel), so adding a
    sensor or a noise term never changes another's random stream."""
    words = [int(seed)]
    for n in names:
        digest = hashlib.sha256(str(n).encode()).digest()
        words.extend(int.from_bytes(digest[i:i + 4], 'little') for i in range(0, 16, 4))
    return np.random.default_rng(np.random.SeedSequence(words))
