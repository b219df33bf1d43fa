"""tessera.pointsets against `tessera points gen|post|stats`: the same points bit for bit."""

import threading
import _thread
import time

import numpy as np
import pytest

from conftest import read_points
from tessera import pointsets


def gen(tool, tmp_path, *args):
    out = tmp_path / "gen.txt"
    tool("points", "gen", *args, "-o", out)
    return read_points(out)


def test_generators_equal_the_tool(tool, tmp_path):
    assert np.array_equal(pointsets.random(300, 4), gen(tool, tmp_path, "--method", "random", "-n", 300, "--seed", 4))
    assert np.array_equal(pointsets.jitter(300, 4), gen(tool, tmp_path, "--method", "jitter", "-n", 300, "--seed", 4))
    assert np.array_equal(pointsets.dart(300, 0.75, 4), gen(tool, tmp_path, "--method", "dart", "-n", 300, "--seed", 4))
    assert np.array_equal(pointsets.sobol(300, 4), gen(tool, tmp_path, "--method", "sobol-owen", "-n", 300, "--seed", 4))


def test_fpo_equals_the_tool_bit_for_bit(tool, tmp_path):
    theirs = gen(tool, tmp_path, "--method", "fpo", "-n", 512, "--seed", 3)
    mine, info = pointsets.fpo(pointsets.random(512, 3))
    assert np.array_equal(mine, theirs)
    assert info["mindist"] >= 0.925 and info["iterations"] > 0


def test_plain_fpo_equals_the_tool_and_differs_from_over_relaxed(tool, tmp_path):
    theirs = gen(tool, tmp_path, "--method", "fpo", "-n", 256, "--seed", 2, "--over-relaxation", 1)
    plain, _ = pointsets.fpo(pointsets.random(256, 2), over_relaxation=1.0)
    assert np.array_equal(plain, theirs)
    relaxed, _ = pointsets.fpo(pointsets.random(256, 2))
    assert not np.array_equal(plain, relaxed)


def test_ccvt_equals_the_tool_bit_for_bit(tool, tmp_path):
    theirs = gen(tool, tmp_path, "--method", "ccvt", "-n", 256, "--seed", 5, "--samples-per-site", 64)
    mine, info = pointsets.ccvt(pointsets.random(256, 5), samples_per_site=64, seed=5)
    assert np.array_equal(mine, theirs)
    assert info["iterations"] > 0


def test_restricted_fpo_keeps_fixed_points_and_avoids_the_region():
    region = [pointsets.octagon((0.5, 0.5), 0.2)]
    start = pointsets.random(400, 9)
    # The octagon's apothem is 0.2 (1 + sqrt 2) / 2 = 0.2414: start every point outside it.
    start = start[np.abs(start - 0.5).max(axis=1) > 0.2415]
    moved, _ = pointsets.fpo(start, fixed=5, region=region, max_iterations=20, target=0)
    assert np.array_equal(moved[:5], start[:5])
    # Nothing movable inside the octagon (its inscribed square is a conservative test).
    inner = np.abs(moved[5:] - 0.5).max(axis=1) < 0.2 * (1 + np.sqrt(2)) / 2 * 0.7
    assert not inner.any()


def test_post_processes_equal_the_tool(tool, tmp_path):
    base = pointsets.random(64, 2)
    src = tmp_path / "r.txt"
    tool("points", "gen", "--method", "random", "-n", 64, "--seed", 2, "-o", src)
    ranked = tmp_path / "ranked.txt"
    tool("points", "post", src, "--rank", "--seed", 6, "-o", ranked)
    assert np.array_equal(pointsets.rank(base, 6), read_points(ranked))
    lat = tmp_path / "lat.txt"
    tool("points", "post", src, "--latinize", "--seed", 6, "-o", lat)
    assert np.array_equal(pointsets.latinize(base, 6), read_points(lat))
    part = tmp_path / "part.txt"
    tool("points", "post", src, "--partition", 4, "--seed", 6, "-o", part)
    subset, info = pointsets.partition(base, 4, 6)
    grouped = np.concatenate([base[subset == s] for s in range(4)])
    assert np.array_equal(grouped, read_points(part))
    assert sorted(np.bincount(subset)) == [16] * 4 and len(info["avg_mindist"]) == 4


def test_stats_equal_the_tool_bit_for_bit(tool, tmp_path):
    pts, _ = pointsets.fpo(pointsets.random(256, 3))
    path = tmp_path / "f.txt"
    tool("points", "gen", "--method", "fpo", "-n", 256, "--seed", 3, "-o", path)
    line = tool("points", "stats", path, "--exact").splitlines()[1].split()
    s = pointsets.stats(pts)
    keys = ["mindist", "avg_mindist", "psi", "psi_bond", "energy", "star_discrepancy"]
    # --exact prints 17 significant digits: the doubles round-trip exactly.
    assert [s[k] for k in keys] == [float(v) for v in line[2:8]]
    # The thesis's properties of FPO points (Table 4.1 level).
    assert s["mindist"] >= 0.925 and s["avg_mindist"] > 0.92


def test_rdf_and_spectrum_of_random_points_are_flat():
    sets = [pointsets.random(1024, k) for k in range(1, 5)]
    r, g = pointsets.rdf(sets)
    assert r.shape == g.shape and abs(g[r > 1].mean() - 1) < 0.05
    spec = pointsets.spectrum(sets)
    w = spec["half_width"]
    assert spec["power"].shape == (2 * w + 1, 2 * w + 1)
    assert abs(spec["radial_power"][1:].mean() - 1) < 0.1


def test_bad_input_raises_value_error():
    with pytest.raises(ValueError, match="outside"):
        pointsets.stats(np.array([[0.5, 0.5], [1.5, 0.2], [0.1, 0.1]]))
    with pytest.raises(ValueError, match="variant"):
        pointsets.fpo(pointsets.random(16, 1), variant="fast")
    with pytest.raises(ValueError, match="over_relaxation"):
        pointsets.fpo(pointsets.random(16, 1), over_relaxation=2.0)
    with pytest.raises(ValueError, match="same n"):
        pointsets.rdf([pointsets.random(16, 1), pointsets.random(17, 1)])
    with pytest.raises(ValueError):
        pointsets.partition(pointsets.random(10, 1), 3)
    with pytest.raises(ValueError, match="n:"):
        pointsets.random(0)
    with pytest.raises(TypeError):
        pointsets.stats(np.zeros((4, 3)))


def test_outputs_are_not_copied_and_inputs_not_modified():
    start = pointsets.random(128, 1)
    before = start.copy()
    out, _ = pointsets.fpo(start, max_iterations=3)
    assert np.array_equal(start, before)
    assert not out.flags.owndata and out.base is not None and not np.shares_memory(out, start)


def test_ctrl_c_interrupts_a_long_optimisation_promptly():
    big = pointsets.random(1 << 17, 1)
    timer = threading.Timer(0.5, _thread.interrupt_main)
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        pointsets.fpo(big, target=0.999, max_iterations=1000)
    timer.cancel()
    # An uninterrupted run takes minutes; the interrupt lands at the next progress call.
    assert time.monotonic() - start < 30


def test_long_calls_release_the_gil():
    ticks = []
    done = threading.Event()

    def tick():
        while not done.is_set():
            ticks.append(1)
            time.sleep(0.001)

    t = threading.Thread(target=tick)
    t.start()
    try:
        pointsets.fpo(pointsets.random(1 << 14, 2), max_iterations=8, target=0)
    finally:
        done.set()
        t.join()
    assert len(ticks) > 10
