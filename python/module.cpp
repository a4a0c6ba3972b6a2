// _symskel: the native half of the Python module `symskel` (python/symskel/__init__.py is the other). NumPy arrays
// in and out; parameters arrive as the text of a parameter file and results leave as the text of the result JSON,
// so that Python sees exactly the names, checks and messages of `symskel detect --params` and `--out`.
#include <symskel/core/completion.h>
#include <symskel/core/error.h>
#include <symskel/core/evaluated_detection.h>
#include <symskel/core/evaluation.h>
#include <symskel/core/pipeline.h>
#include <symskel/core/skeleton_choice.h>
#include <symskel/io/cloud_io.h>
#include <symskel/io/labelled_cloud.h>
#include <symskel/io/result_io.h>
#include <symskel/io/skeleton_io.h>
#include <symskel/io/symmetry_truth.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace py = pybind11;
namespace core = symskel::core;
namespace io = symskel::io;

namespace {

using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Ints = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

std::string shapeText(const py::array& array) {
  std::string text = "(";
  for (py::ssize_t d = 0; d < array.ndim(); ++d) text += (d ? ", " : "") + std::to_string(array.shape(d));
  return text + (array.ndim() == 1 ? ",)" : ")");
}

/// Rows of an (N, 3) array of finite numbers; ValueError naming `what` otherwise.
std::vector<core::Vec3> vectors(const Doubles& array, const char* what) {
  if (array.ndim() != 2 || array.shape(1) != 3) {
    throw py::value_error(std::string(what) + ": expected an array of shape (N, 3), got shape " + shapeText(array));
  }
  const auto rows = array.unchecked<2>();
  std::vector<core::Vec3> out(static_cast<std::size_t>(rows.shape(0)));
  for (py::ssize_t i = 0; i < rows.shape(0); ++i) {
    out[static_cast<std::size_t>(i)] = core::Vec3(rows(i, 0), rows(i, 1), rows(i, 2));
    if (!out[static_cast<std::size_t>(i)].allFinite()) {
      throw py::value_error(std::string(what) + ": row " + std::to_string(i) + " is not finite");
    }
  }
  return out;
}

/// Rows of an (N, K) integer array, each entry in [0, bound).
template <std::size_t K>
std::vector<std::array<int, K>> indexRows(const Ints& array, std::size_t bound, const char* what) {
  if (array.ndim() != 2 || array.shape(1) != static_cast<py::ssize_t>(K)) {
    throw py::value_error(std::string(what) + ": expected an integer array of shape (N, " + std::to_string(K) +
                          "), got shape " + shapeText(array));
  }
  const auto rows = array.unchecked<2>();
  std::vector<std::array<int, K>> out(static_cast<std::size_t>(rows.shape(0)));
  for (py::ssize_t i = 0; i < rows.shape(0); ++i) {
    for (std::size_t k = 0; k < K; ++k) {
      const std::int64_t v = rows(i, static_cast<py::ssize_t>(k));
      if (v < 0 || static_cast<std::uint64_t>(v) >= bound) {
        throw py::value_error(std::string(what) + ": row " + std::to_string(i) + " names index " + std::to_string(v) +
                              ", expected 0 to " + std::to_string(static_cast<long long>(bound) - 1));
      }
      out[static_cast<std::size_t>(i)][k] = static_cast<int>(v);
    }
  }
  return out;
}

core::PointCloud cloudOf(const Doubles& points, const std::optional<Doubles>& normals) {
  core::PointCloud cloud;
  cloud.points = vectors(points, "points");
  if (cloud.points.empty()) throw py::value_error("points: expected at least one point");
  if (normals) {
    cloud.normals = vectors(*normals, "normals");
    if (cloud.normals.size() != cloud.points.size()) {
      throw py::value_error("normals: expected one per point (" + std::to_string(cloud.points.size()) + "), got " +
                            std::to_string(cloud.normals.size()));
    }
  }
  return cloud;
}

core::Skeleton skeletonOf(const Doubles& nodes, const Ints& edges) {
  core::Skeleton skeleton;
  skeleton.nodes = vectors(nodes, "skeleton nodes");
  for (const auto& e : indexRows<2>(edges, skeleton.nodes.size(), "skeleton edges")) {
    if (e[0] == e[1])
      throw py::value_error("skeleton edges: an edge joins node " + std::to_string(e[0]) + " to itself");
    skeleton.edges.emplace_back(e[0], e[1]);
  }
  return skeleton;
}

std::vector<std::array<int, 3>> trianglesOf(const std::optional<Ints>& faces, std::size_t pointCount) {
  if (!faces) return {};
  return indexRows<3>(*faces, pointCount, "faces");
}

template <typename T>
py::array_t<T> array1(const std::vector<T>& values) {
  py::array_t<T> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

py::array_t<double> array3(const std::vector<core::Vec3>& rows) {
  py::array_t<double> out({static_cast<py::ssize_t>(rows.size()), py::ssize_t{3}});
  auto view = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (int k = 0; k < 3; ++k) view(static_cast<py::ssize_t>(i), k) = rows[i][k];
  }
  return out;
}

py::array_t<int> edgeArray(const core::Skeleton& skeleton) {
  py::array_t<int> out({static_cast<py::ssize_t>(skeleton.edges.size()), py::ssize_t{2}});
  auto view = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < skeleton.edges.size(); ++i) {
    view(static_cast<py::ssize_t>(i), 0) = skeleton.edges[i].first;
    view(static_cast<py::ssize_t>(i), 1) = skeleton.edges[i].second;
  }
  return out;
}

/// Ctrl-C while the core works: the calling thread looks at Python's signals every 50 ms (with the GIL; the core
/// runs without it) and asks the core to stop, which then raises KeyboardInterrupt.
class InterruptSink final : public core::ProgressSink {
 public:
  void report(double, std::string_view) override { poll(); }
  [[nodiscard]] bool cancelled() const override {
    poll();
    return interrupted_;
  }
  [[nodiscard]] bool interrupted() const { return interrupted_; }

 private:
  void poll() const {
    if (interrupted_ || std::this_thread::get_id() != caller_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(50)) return;
    last_ = now;
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) interrupted_ = true;  // the exception stays set for the caller
  }
  std::thread::id caller_ = std::this_thread::get_id();
  mutable std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
  mutable bool interrupted_ = false;
};

[[noreturn]] void raiseInterrupt() { throw py::error_already_set(); }

core::Params paramsOf(const std::string& json) { return io::parseParamsJson(json, "params", core::Params{}); }

/// detect(points, nodes, edges, normals, faces, params) -> (result JSON text, arrays)
py::tuple detect(const Doubles& points, const std::optional<Doubles>& nodes, const std::optional<Ints>& edges,
                 const std::optional<Doubles>& normals, const std::optional<Ints>& faces,
                 const std::string& paramsJson) {
  const core::Params params = paramsOf(paramsJson);
  core::PipelineInputs inputs;
  inputs.cloud = cloudOf(points, normals);
  inputs.cloudName = "points";
  const std::vector<std::array<int, 3>> triangles = trianglesOf(faces, inputs.cloud.size());
  if (nodes.has_value() != edges.has_value()) throw py::value_error("skeleton: expected both nodes and edges");
  if (nodes) inputs.skeleton = skeletonOf(*nodes, *edges);

  InterruptSink sink;
  std::optional<core::SkeletonChoice> choice;
  core::DetectionResult result;
  {
    py::gil_scoped_release release;
    if (!nodes) {
      choice = core::chooseSkeleton(inputs.cloud, params, &sink, 0, triangles.empty() ? nullptr : &triangles);
      if (choice->status != core::Status::Cancelled) {
        inputs.skeleton = choice->extraction.skeleton;
        inputs.surfaceMap = choice->extraction.pointToNode;
      }
    }
    if (!sink.interrupted()) result = core::detectSymmetry(inputs, params, &sink);
  }
  if (sink.interrupted() || result.status == core::Status::Cancelled) raiseInterrupt();

  io::ResultSource source;
  source.cloudPath = "points";
  source.skeletonPath = nodes ? "skeleton" : "";
  source.pointCount = inputs.cloud.size();
  if (choice) choice->extraction = core::SkeletonExtraction{};  // the result JSON lists the candidates only
  const std::string text = io::formatResultJson(result, source, choice ? &*choice : nullptr);

  const core::EvaluatedDetection evaluated = core::evaluatedDetection(result);
  const io::PointAttributes labels = io::labelledAttributes(inputs.cloud, result);
  py::dict arrays;
  arrays["partner"] = array1(evaluated.detectedPartner);
  arrays["sample_region"] = array1(evaluated.sampleRegion);
  arrays["sample_orbit"] = array1(evaluated.sampleOrbit);
  arrays["region_counterpart"] = array1(evaluated.regionCounterpart);
  arrays["point_cluster"] = array1(labels.label);
  arrays["point_region"] = array1(labels.region);
  arrays["point_partner"] = array1(labels.partner);
  if (result.confidence) arrays["sample_distortion"] = array1(result.confidence->sampleDistortion);
  return py::make_tuple(text, arrays);
}

py::dict skeletonize(const Doubles& points, const std::optional<Ints>& faces, const std::string& paramsJson) {
  const core::Params params = paramsOf(paramsJson);
  const core::PointCloud cloud = cloudOf(points, std::nullopt);
  const std::vector<std::array<int, 3>> triangles = trianglesOf(faces, cloud.size());
  InterruptSink sink;
  core::SkeletonChoice choice;
  {
    py::gil_scoped_release release;
    choice = core::chooseSkeleton(cloud, params, &sink, 0, triangles.empty() ? nullptr : &triangles);
  }
  if (sink.interrupted() || choice.status == core::Status::Cancelled) raiseInterrupt();
  py::dict out;
  out["nodes"] = array3(choice.extraction.skeleton.nodes);
  out["edges"] = edgeArray(choice.extraction.skeleton);
  out["point_to_node"] = array1(choice.extraction.pointToNode);
  out["notes"] = choice.extraction.notes;
  py::list candidates;
  for (const core::SkeletonCandidate& c : choice.candidates) {
    py::dict d;
    d["method"] = c.method;
    d["seed"] = c.seed;
    d["nodes"] = c.nodes;
    d["terminals"] = c.terminals;
    d["junctions"] = c.junctions;
    d["confidence"] = c.confidence;
    d["agreement"] = c.agreement;
    d["error"] = c.error;
    candidates.append(d);
  }
  out["candidates"] = candidates;
  out["kept"] = choice.chosen;
  out["rule"] = choice.rule == core::SkeletonChoiceRule::Confidence ? "confidence" : "agreement";
  return out;
}

const char* noteName(core::CompletionNote note) {
  switch (note) {
    case core::CompletionNote::NoTargetNodes:
      return "no_target_nodes";
    case core::CompletionNote::NoIntactPartner:
      return "no_intact_partner";
    case core::CompletionNote::PlaneUndetermined:
      return "plane_undetermined";
    case core::CompletionNote::IcpNoOverlap:
      return "icp_no_overlap";
    case core::CompletionNote::IcpNotImproved:
      return "icp_not_improved";
    case core::CompletionNote::NothingMissing:
      return "nothing_missing";
    case core::CompletionNote::PoorFit:
      return "poor_fit";
  }
  return "unknown";
}

/// complete(points, nodes, edges, normals, spheres (K, 4), index holes, params): detection, then §4.6.
py::dict complete(const Doubles& points, const std::optional<Doubles>& nodes, const std::optional<Ints>& edges,
                  const std::optional<Doubles>& normals, const std::optional<Doubles>& spheres,
                  const std::vector<std::vector<int>>& indexHoles, const std::string& paramsJson) {
  const core::Params params = paramsOf(paramsJson);
  core::PipelineInputs inputs;
  inputs.cloud = cloudOf(points, normals);
  inputs.cloudName = "points";
  if (nodes.has_value() != edges.has_value()) throw py::value_error("skeleton: expected both nodes and edges");
  if (nodes) inputs.skeleton = skeletonOf(*nodes, *edges);
  std::vector<core::Hole> holes;
  if (spheres) {
    if (spheres->ndim() != 2 || spheres->shape(1) != 4) {
      throw py::value_error("holes: expected spheres as an array of shape (K, 4) (x, y, z, radius), got shape " +
                            shapeText(*spheres));
    }
    const auto rows = spheres->unchecked<2>();
    for (py::ssize_t i = 0; i < rows.shape(0); ++i) {
      holes.push_back(core::Hole::sphere(core::Vec3(rows(i, 0), rows(i, 1), rows(i, 2)), rows(i, 3)));
    }
  }
  for (const std::vector<int>& indices : indexHoles) holes.push_back(core::Hole::fromIndices(indices));
  if (holes.empty()) throw py::value_error("holes: expected at least one hole");

  InterruptSink sink;
  core::DetectionResult detection;
  core::CompletionResult completion;
  {
    py::gil_scoped_release release;
    if (!nodes) {
      core::SkeletonChoice choice = core::chooseSkeleton(inputs.cloud, params, &sink);
      inputs.skeleton = std::move(choice.extraction.skeleton);
      inputs.surfaceMap = std::move(choice.extraction.pointToNode);
    }
    if (!sink.interrupted()) detection = core::detectSymmetry(inputs, params, &sink);
    if (!sink.interrupted() && detection.status == core::Status::Ok) {
      completion =
          core::completeHoles(core::completionInputs(inputs.cloud, detection), holes, params.completion, &sink);
    }
  }
  if (sink.interrupted() || detection.status == core::Status::Cancelled ||
      completion.status == core::Status::Cancelled) {
    raiseInterrupt();
  }
  py::dict out;
  out["points"] = array3(completion.points);
  if (!completion.normals.empty()) out["normals"] = array3(completion.normals);
  out["source_point"] = array1(completion.sourcePoint);
  out["hole"] = array1(completion.hole);
  py::list perHole;
  for (const core::HoleCompletion& h : completion.holes) {
    py::dict d;
    d["centre"] = std::vector<double>{h.centre.x(), h.centre.y(), h.centre.z()};
    d["radius"] = h.radius;
    d["spacing"] = h.spacing;
    d["points_added"] = h.pointsAdded;
    d["transported"] = h.transported;
    d["icp_iterations"] = h.icpIterations;
    d["initial_residual"] = h.initialResidual;
    d["icp_residual"] = h.icpResidual;
    py::list notes;
    for (core::CompletionNote note : h.notes) notes.append(noteName(note));
    d["notes"] = notes;
    perHole.append(d);
  }
  out["holes"] = perHole;
  out["confidence"] = detection.confidence ? detection.confidence->score : 0.0;
  return out;
}

std::vector<int> intVector(const Ints& array, const char* what) {
  if (array.ndim() != 1) throw py::value_error(std::string(what) + ": expected a 1-D integer array");
  return {array.data(), array.data() + array.shape(0)};
}

/// evaluate(points, samples, partner, sample_region, region_counterpart, sample_orbit, true partners, faces)
py::dict evaluate(const Doubles& points, const Ints& samples, const Ints& partner, const Ints& sampleRegion,
                  const Ints& regionCounterpart, const Ints& sampleOrbit,
                  const std::vector<std::vector<int>>& truePartners, const std::optional<Ints>& faces) {
  const std::vector<core::Vec3> p = vectors(points, "points");
  core::EvaluatedDetection detection;
  detection.samples = intVector(samples, "samples");
  detection.detectedPartner = intVector(partner, "partner");
  detection.sampleRegion = intVector(sampleRegion, "sample_region");
  detection.regionCounterpart = intVector(regionCounterpart, "region_counterpart");
  detection.sampleOrbit = intVector(sampleOrbit, "sample_orbit");
  const std::vector<std::array<int, 3>> triangles = trianglesOf(faces, p.size());
  core::CorrespondenceEvaluation e;
  {
    py::gil_scoped_release release;
    e = core::evaluateCorrespondence(p, detection, truePartners, triangles);
  }
  py::dict out;
  out["evaluated"] = e.evaluatedCount;
  out["mapped"] = e.mappedCount;
  out["coverage"] = e.coverage;
  out["rate_at_5"] = e.diagonal.atReport;
  out["rate_at_10"] = e.diagonal.atSecond;
  out["orbit_consistency"] = e.orbitConsistency;
  out["region_consistency"] = e.regionConsistency;
  out["thresholds"] = array1(e.thresholds);
  out["rate"] = array1(e.diagonal.rate);
  out["sample_error"] = array1(e.sampleError);
  if (e.hasArea) out["rate_sqrt_area"] = array1(e.sqrtArea.rate);
  return out;
}

py::tuple readCloud(const std::string& path) {
  std::vector<std::array<int, 3>> triangles;
  core::PointCloud cloud;
  {
    py::gil_scoped_release release;
    cloud = io::readPointCloud(path, io::CloudReadOptions{}, &triangles);
  }
  py::object normals = cloud.hasNormals() ? py::object(array3(cloud.normals)) : py::none();
  py::object faces = py::none();
  if (!triangles.empty()) {
    py::array_t<int> f({static_cast<py::ssize_t>(triangles.size()), py::ssize_t{3}});
    auto view = f.mutable_unchecked<2>();
    for (std::size_t i = 0; i < triangles.size(); ++i) {
      for (int k = 0; k < 3; ++k) view(static_cast<py::ssize_t>(i), k) = triangles[i][static_cast<std::size_t>(k)];
    }
    faces = f;
  }
  return py::make_tuple(array3(cloud.points), normals, faces);
}

py::tuple readSkeleton(const std::string& path) {
  const core::Skeleton skeleton = io::readSkeleton(path);
  return py::make_tuple(array3(skeleton.nodes), edgeArray(skeleton));
}

std::vector<std::vector<int>> readTruth(const std::string& path, std::size_t pointCount) {
  return io::readSymmetryTruth(path, pointCount).partners;
}

}  // namespace

PYBIND11_MODULE(_symskel, m) {
  m.doc() = "Native half of symskel (see help(symskel))";
  // Bad input and parameters are ValueErrors (their messages as the CLI's), a failed write an OSError.
  py::register_exception<symskel::InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<symskel::ParameterError>(m, "ParameterError", PyExc_ValueError);
  py::register_exception<symskel::OutputError>(m, "OutputError", PyExc_OSError);
  m.def("detect", &detect);
  m.def("skeletonize", &skeletonize);
  m.def("complete", &complete);
  m.def("evaluate", &evaluate);
  m.def("read_cloud", &readCloud);
  m.def("read_skeleton", &readSkeleton);
  m.def("read_truth", &readTruth);
  m.def("parameter_table", [] { return io::parameterTableJson(core::Params{}); });
}
