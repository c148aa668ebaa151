"""Streaming moments: merging chunks' moments is adding their rows, bit for bit."""

import numpy as np

from ballthrow.ensemble.stats import Moments


def test_merge_is_add_of_the_rows():
    rng = np.random.default_rng(1)
    chunks = [rng.normal(3.0, 2.0, (n, 2)) for n in (700, 1, 0, 1300)]
    added, merged = Moments(2), Moments(2)
    for c in chunks:
        added.add(c)
        part = Moments(2)
        part.add(c)
        merged.merge(part)
    assert merged.n == added.n == 2001
    assert np.array_equal(merged.mean, added.mean) and np.array_equal(merged.m2, added.m2)
    allrows = np.concatenate(chunks)
    assert np.allclose(merged.mean, allrows.mean(axis=0)) and np.allclose(merged.cov, np.cov(allrows.T))
