"""SymSkel: skeleton-based intrinsic symmetry detection on point clouds (Jiang, Xu, Cheng, Zhang 2013).

    import symskel
    points, normals, faces = symskel.read_cloud("elephant.obj")
    result = symskel.detect(points, symskel.read_skeleton("elephant.tgf"))
    for region in result["regions"]:
        print(region["id"], region["kind"], len(region["samples"]))

Points are NumPy arrays of shape (N, 3); a skeleton is a pair (nodes (K, 3), edges (E, 2)), or None to extract one.
Parameters go by their names in `symskel params` as keywords, with "." written "_" (similarity_threshold=0.05),
or as a dict (params={"similarity.threshold": 0.05, "preset": "paper"}). Results are dicts with the keys of the
result JSON (`symskel detect --out`), lists of numbers as NumPy arrays. Bad input raises ValueError (InputError,
ParameterError) with the CLI's message; Ctrl-C stops a running call with KeyboardInterrupt.
"""

import json

import numpy as np

from . import _symskel
from ._symskel import InputError, OutputError, ParameterError

__all__ = ["detect", "skeletonize", "complete", "evaluate", "read_cloud", "read_skeleton", "read_truth",
           "InputError", "ParameterError", "OutputError"]


def _parameter_names():
    # Every name of `symskel params`, by its keyword spelling ("point_map.k" -> "point_map_k").
    table = json.loads(_symskel.parameter_table())
    return {p["name"].replace(".", "_"): p["name"] for p in table["parameters"]}


_NAMES = None


def _params_json(params, keywords):
    global _NAMES
    merged = dict(params or {})
    if keywords:
        if _NAMES is None:
            _NAMES = _parameter_names()
        for key, value in keywords.items():
            if key not in _NAMES and key != "preset":
                raise ParameterError(f"unknown parameter '{key}' (the names of `symskel params`, '.' written '_')")
            merged[_NAMES.get(key, key)] = value
    for key, value in merged.items():
        if isinstance(value, np.generic):
            merged[key] = value.item()
    return json.dumps(merged)


def _skeleton_arrays(skeleton):
    if skeleton is None:
        return None, None
    if isinstance(skeleton, str):
        return _symskel.read_skeleton(skeleton)
    if isinstance(skeleton, dict):
        return np.asarray(skeleton["nodes"], dtype=float), np.asarray(skeleton["edges"], dtype=np.int64)
    nodes, edges = skeleton
    return np.asarray(nodes, dtype=float), np.asarray(edges, dtype=np.int64).reshape(-1, 2)


def _as_arrays(value):
    # The result JSON's lists as NumPy arrays: rows of numbers as 2-D arrays, lists of integers as int arrays.
    if isinstance(value, dict):
        return {k: _as_arrays(v) for k, v in value.items()}
    if isinstance(value, list):
        if value and all(isinstance(v, dict) for v in value):
            return [_as_arrays(v) for v in value]
        try:
            array = np.asarray(value)
        except ValueError:
            return [_as_arrays(v) for v in value]
        if array.dtype.kind in "iuf" and array.ndim in (1, 2):
            return array
        return value
    return value


def _optional(array, dtype):
    return None if array is None else np.asarray(array, dtype=dtype)


def detect(points, skeleton=None, *, normals=None, faces=None, params=None, **keywords):
    """Detects the intrinsic symmetry of `points` (N, 3).

    skeleton: (nodes, edges), a dict with "nodes" and "edges", a skeleton file's path, or None to extract one
    (from the mesh's `faces` (F, 3) where given). Returns the result JSON as a dict (regions, clusters, point_pairs,
    confidence, stats, ...; with an extracted skeleton also skeleton_choice), plus per sample "partner" (point index,
    -1 none), "sample_region", "sample_orbit", per point "point_region", "point_cluster", "point_partner", and
    "region_counterpart" (the region each region's points map into). A region's "samples" are point indices.
    """
    nodes, edges = _skeleton_arrays(skeleton)
    text, arrays = _symskel.detect(np.asarray(points, dtype=float), nodes, edges, _optional(normals, float),
                                   _optional(faces, np.int64), _params_json(params, keywords))
    result = _as_arrays(json.loads(text))
    result.update(arrays)
    return result


def skeletonize(points, *, faces=None, params=None, **keywords):
    """Extracts a curve skeleton of `points`: the candidates of `symskel skeletonize`, the most confident kept.

    Returns {"nodes" (K, 3), "edges" (E, 2), "point_to_node" (N,), "candidates" [...], "kept", "rule", "notes"}.
    """
    return _symskel.skeletonize(np.asarray(points, dtype=float), _optional(faces, np.int64),
                                _params_json(params, keywords))


def complete(points, holes, skeleton=None, *, normals=None, params=None, **keywords):
    """Fills `holes` of the scan `points` from their symmetric counterparts (paper section 4.6).

    holes: a list of spheres (x, y, z, radius) in the cloud's units and/or arrays of point indices that border
    the hole (as painted in the studio). Returns {"points" (A, 3) new points, "source_point" (A,), "hole" (A,),
    "holes" [{"points_added", "radius", "icp_residual", "notes", ...}], "confidence"}; `points` is not changed.
    """
    spheres, indices = [], []
    for hole in holes:
        hole = np.asarray(hole)
        if hole.dtype.kind in "iu":
            indices.append([int(i) for i in hole.ravel()])
        elif hole.shape == (4,):
            spheres.append(hole.astype(float))
        else:
            raise ValueError(f"holes: expected (x, y, z, radius) or an array of point indices, got {hole!r}")
    nodes, edges = _skeleton_arrays(skeleton)
    return _symskel.complete(np.asarray(points, dtype=float), nodes, edges, _optional(normals, float),
                             np.asarray(spheres, dtype=float).reshape(-1, 4) if spheres else None, indices,
                             _params_json(params, keywords))


def evaluate(points, result, truth, *, faces=None):
    """Scores a detect() result against a ground-truth symmetric map, as `symskel eval`.

    truth: per point its partner index (-1 none), a list of partner lists, or a path (X.vts with X.sym.vts, or a
    partner list file). Returns {"rate_at_5", "rate_at_10", "coverage", "orbit_consistency", "region_consistency",
    "thresholds", "rate", "sample_error", ...}; rates relative to the bounding-box diagonal.
    """
    points = np.asarray(points, dtype=float)
    if isinstance(truth, str):
        partners = _symskel.read_truth(truth, len(points))
    else:
        partners = [([] if p < 0 else [int(p)]) if np.isscalar(p) else [int(q) for q in p] for p in truth]
    ints = lambda key: np.asarray(result[key], dtype=np.int64)
    return _symskel.evaluate(points, ints("samples"), ints("partner"), ints("sample_region"),
                             ints("region_counterpart"), ints("sample_orbit"), partners,
                             _optional(faces, np.int64))


def read_cloud(path):
    """Reads a cloud or mesh as `symskel` does: returns (points (N, 3), normals or None, faces (F, 3) or None)."""
    return _symskel.read_cloud(str(path))


def read_skeleton(path):
    """Reads a curve skeleton file (.cg .obj .ply .tgf .skeleton .swc ...): returns (nodes (K, 3), edges (E, 2))."""
    return _symskel.read_skeleton(str(path))


def read_truth(path, point_count):
    """Reads a ground-truth symmetric map: each point's list of true partners."""
    return _symskel.read_truth(str(path), int(point_count))
