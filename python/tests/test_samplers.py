"""tessera.samplers against `tessera samplers dump`/`list`: the same values bit for bit."""

import numpy as np
import pytest

from tessera import samplers


def dump(tool, name, spp, pixel, res, dims, seed):
    out = tool("samplers", "dump", "--sampler", name, "--spp", spp, "--pixel", f"{pixel[0]},{pixel[1]}",
               "--res", f"{res[0]}x{res[1]}", "--dims", dims, "--seed", seed)
    rows = [line.split()[1:] for line in out.splitlines() if line and not line.startswith("#")]
    # The dump prints floats with 9 significant digits: an exact round trip of float32.
    return np.array(rows, dtype=np.float64).astype(np.float32)


def test_list_matches_the_registry(tool):
    names = [s["name"] for s in samplers.list()]
    # One line per sampler; its options follow on indented lines.
    listed = [line.split()[0] for line in tool("samplers", "list").splitlines()
              if line.strip() and not line[0].isspace()]
    assert names == listed
    assert all(s["description"] for s in samplers.list())


# `fpo` and `ccvt` need a film-wide optimised point set (points=FILE): the tessera tool builds
# and caches one (tools/film_point_cache.cpp); the Python package has no such provider, so they
# are compared only where a set is given (not here).
PER_PIXEL = [s["name"] for s in samplers.list() if s["name"] not in ("fpo", "ccvt")]


@pytest.mark.parametrize("name", PER_PIXEL)
def test_pixel_samples_equal_the_tool_bit_for_bit(tool, name):
    for pixel, spp, seed in [((0, 0), 4, 1), ((5, 3), 16, 7), ((7, 7), 3, 0)]:
        s = samplers.create(name, spp=spp, seed=seed, resolution=(8, 8))
        mine = s.samples(pixel, dims=2 + 6)
        theirs = dump(tool, name, spp, pixel, (8, 8), 6, seed)
        assert mine.dtype == np.float32
        assert mine.shape == theirs.shape
        assert np.array_equal(mine, theirs), name


@pytest.mark.parametrize("name", PER_PIXEL)
def test_film_samples_are_the_pixels_samples(name):
    s = samplers.create(name, spp=4, seed=3, resolution=(6, 5))
    film = s.film_samples(dims=5)
    counts = s.pixel_counts()
    assert counts.shape == (5, 6) and film.shape == (counts.sum(), 5)
    row = 0
    for y in range(5):
        for x in range(6):
            px = s.samples((x, y), dims=5)
            assert len(px) == counts[y, x] == s.samples_in_pixel((x, y))
            block = film[row:row + len(px)]
            assert np.array_equal(block[:, 2:], px[:, 2:])
            assert np.all(np.floor(block[:, 0]) == x) and np.all(np.floor(block[:, 1]) == y)
            assert np.allclose(block[:, :2] - [x, y], px[:, :2], atol=1e-5)
            row += len(px)
    assert np.all((film[:, 2:] >= 0) & (film[:, 2:] < 1))


def test_bad_input_raises_value_error_with_the_library_message():
    with pytest.raises(ValueError, match="unknown sampler 'nope'.*sobol"):
        samplers.create("nope")
    with pytest.raises(ValueError, match="spp"):
        samplers.create("sobol", spp=0)
    s = samplers.create("sobol", spp=4, resolution=(4, 4))
    with pytest.raises(ValueError, match="outside the film"):
        s.samples((4, 0))
    with pytest.raises(ValueError, match="dims"):
        s.samples((0, 0), dims=1)
    with pytest.raises(ValueError, match="resolution"):
        samplers.create("sobol", spp=4).film_samples()


def test_outputs_wrap_library_memory_without_a_copy():
    a = samplers.create("sobol", spp=4, resolution=(4, 4)).film_samples(dims=4)
    # numpy does not own the buffer: it is the C++ vector the loop filled, handed over once.
    assert not a.flags.owndata and a.base is not None
    assert a.flags.c_contiguous


def test_keyword_options_are_the_samplers_own(tool):
    s = samplers.create("fpo-tiled", spp=4, seed=2, resolution=(8, 8), tiling="deterministic")
    theirs = dump(tool, "fpo-tiled:tiling=deterministic", 4, (3, 4), (8, 8), 4, 2)
    assert np.array_equal(s.samples((3, 4), dims=6), theirs)
    plain = samplers.create("fpo-tiled", spp=4, seed=2, resolution=(8, 8)).samples((3, 4), dims=2)
    assert plain.shape != theirs[:, :2].shape or not np.array_equal(plain, theirs[:, :2])
    with pytest.raises(ValueError, match="nope"):
        samplers.create("fpo-tiled", spp=4, resolution=(8, 8), nope=1)
