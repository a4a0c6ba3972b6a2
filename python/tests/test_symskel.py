"""The Python module on the bundled samples (SYMSKEL_SAMPLES: resources/samples)."""

import os
import pathlib

import numpy as np
import pytest

import symskel

SAMPLES = pathlib.Path(os.environ.get("SYMSKEL_SAMPLES", pathlib.Path(__file__).parents[2] / "resources/samples"))


@pytest.fixture(scope="module")
def elephant():
    points, normals, faces = symskel.read_cloud(SAMPLES / "elephant.obj")
    nodes, edges = symskel.read_skeleton(SAMPLES / "elephant.tgf")
    return points, faces, (nodes, edges)


@pytest.fixture(scope="module")
def detected(elephant):
    points, _, skeleton = elephant
    return symskel.detect(points, skeleton)


def test_reading_gives_arrays(elephant):
    points, faces, (nodes, edges) = elephant
    assert points.shape[1] == 3 and points.dtype == np.float64 and len(points) > 1000
    assert faces.shape[1] == 3 and faces.max() < len(points)
    assert nodes.shape == (25, 3) and edges.shape == (24, 2)


def test_detect_returns_the_result_json_with_arrays(detected, elephant):
    points = elephant[0]
    assert detected["format"] == "symskel-result"
    samples = detected["samples"]
    assert samples.ndim == 1 and len(samples) == detected["stats"]["samples"]
    assert samples.min() >= 0 and samples.max() < len(points)
    assert len(detected["regions"]) >= 2
    kinds = {r["kind"] for r in detected["regions"]}
    assert kinds <= {"self", "pair"} and "pair" in kinds
    for region in detected["regions"]:
        assert set(region["samples"]) <= set(samples)  # point indices
    assert detected["partner"].shape == samples.shape
    assert detected["point_region"].shape == (len(points),)
    assert 0.0 <= detected["confidence"]["estimated_rate"] <= 1.0


def test_the_elephants_map_is_a_mirror(detected, elephant):
    # The elephant is mirror-symmetric in x: a partner lies across the plane, at about the same y and z.
    points = elephant[0]
    samples, partner = detected["samples"], detected["partner"]
    mapped = partner >= 0
    assert mapped.mean() > 0.9
    a, b = points[samples[mapped]], points[partner[mapped]]
    diagonal = np.linalg.norm(points.max(0) - points.min(0))
    close = np.linalg.norm(b - a * np.array([-1, 1, 1]), axis=1) < 0.05 * diagonal
    assert close.mean() > 0.8


def test_parameters_by_keyword_and_dict(elephant):
    points, _, skeleton = elephant
    few = symskel.detect(points, skeleton, sampling_count=500)
    assert few["stats"]["samples"] == 500 and few["params"]["sampling.count"] == 500
    paper = symskel.detect(points, skeleton, params={"preset": "paper", "sampling.count": 500})
    assert paper["params"]["vote.threshold"] == pytest.approx(0.1)


def test_bad_parameters_and_input_raise_value_errors(elephant):
    points, _, skeleton = elephant
    with pytest.raises(ValueError, match="no_such"):
        symskel.detect(points, skeleton, no_such=1)
    with pytest.raises(ValueError, match="sampling.count"):
        symskel.detect(points, skeleton, sampling_count=-5)
    with pytest.raises(ValueError, match=r"shape \(N, 3\)"):
        symskel.detect(points[:, :2], skeleton)
    bad = points.copy()
    bad[7, 1] = np.nan
    with pytest.raises(ValueError, match="row 7 is not finite"):
        symskel.detect(bad, skeleton)
    with pytest.raises(ValueError, match="index 99"):
        symskel.detect(points, (skeleton[0], np.array([[0, 99]])))
    with pytest.raises(ValueError, match="missing.obj"):
        symskel.read_cloud("missing.obj")


def test_evaluate_scores_against_a_mirror_truth(detected, elephant):
    points = elephant[0]
    # The truth of an x-mirror: each point's nearest mirrored point.
    mirrored = points * np.array([-1, 1, 1])
    d = ((mirrored[:, None, :] - points[None, :, :]) ** 2).sum(-1)
    truth = d.argmin(1)
    report = symskel.evaluate(points, detected, truth)
    assert report["evaluated"] == len(detected["samples"])
    assert 0.8 < report["rate_at_5"] <= 1.0
    assert report["rate"].shape == report["thresholds"].shape


def test_skeletonize_and_detect_without_a_skeleton():
    points, _, _ = symskel.read_cloud(SAMPLES / "test_animation.off")
    skeleton = symskel.skeletonize(points)
    assert skeleton["nodes"].shape[1] == 3 and len(skeleton["edges"]) >= 1
    assert skeleton["point_to_node"].shape == (len(points),)
    assert 0 <= skeleton["kept"] < len(skeleton["candidates"])
    result = symskel.detect(points, sampling_count=500)
    assert result["skeleton_choice"] is not None and len(result["regions"]) >= 1


def test_complete_fills_a_hole_it_cut(elephant):
    points, _, skeleton = elephant
    diagonal = np.linalg.norm(points.max(0) - points.min(0))
    centre = points[np.argmax(points[:, 0])]  # the tip of one side
    radius = 0.04 * diagonal
    keep = np.linalg.norm(points - centre, axis=1) > radius
    filled = symskel.complete(points[keep], [(*centre, radius)], skeleton)
    assert filled["points"].shape[1] == 3
    assert len(filled["holes"]) == 1 and filled["holes"][0]["points_added"] == len(filled["points"])
    assert len(filled["points"]) > 0
    assert np.all(np.linalg.norm(filled["points"] - centre, axis=1) <= radius * 1.01)
    with pytest.raises(ValueError, match="at least one hole"):
        symskel.complete(points[keep], [], skeleton)


def test_the_readme_example_runs(capsys, monkeypatch):
    root = pathlib.Path(__file__).parents[2]
    readme = (root / "README.md").read_text(encoding="utf-8")
    start = readme.index("```python\n") + len("```python\n")
    code = readme[start:readme.index("```", start)]
    monkeypatch.chdir(root)
    exec(compile(code, "README.md", "exec"), {})
    printed = capsys.readouterr().out
    assert "confidence" in printed
    added = int(printed.strip().splitlines()[-1].split()[0])
    assert added > 0
