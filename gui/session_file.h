// Reading `.symskel` session files (JSON, docs/studio.md) into plain values, with Qt Core only: the
// Document applies what this returns, so a malformed session is refused before anything changes, and the reader
// runs without a display (tests/gui, tests/fuzz).
#pragma once

#include "symskel/core/completion.h"
#include "symskel/core/evaluation.h"
#include "symskel/core/params.h"
#include "symskel/core/types.h"

#include <QByteArray>
#include <QJsonArray>
#include <QJsonObject>
#include <QString>

#include <optional>
#include <vector>

namespace symskel::gui {

inline constexpr int kSessionVersion = 1;

/// The key of `distance` in a session's `evaluation` object: "euclidean" or "geodesic".
[[nodiscard]] const char* sessionDistanceKey(core::EvaluationDistance distance);

struct SessionFile {
  core::Params params;  ///< the defaults with the session's `params` applied
  QString cloud;        ///< absolute paths (a relative one is relative to the session file), empty if none
  QString skeleton;
  QString surfaceMap;
  QString groundTruth;
  bool sampleMesh = false;         ///< the cloud is sampled on its faces
  bool extractedSkeleton = false;  ///< the skeleton was extracted in the studio and is extracted again
  bool completedScan = false;      ///< `inputs.completed_scan`: the cloud is the completed scan saved with the session
  std::optional<core::Skeleton> inlineSkeleton;      ///< a skeleton edited by hand, stored in the session
  std::vector<int> inlineMap;                        ///< its point → node map (may be empty)
  std::optional<core::EvaluationDistance> distance;  ///< `evaluation.distance`, if given
  std::optional<double> errorColourLimit;            ///< `evaluation.error_colour_limit` (> 0), if given
  QJsonObject view;                                  ///< the scene's `view` state, applied by the SceneView
  /// `completion.holes`: the Completion panel's holes, [{"points": [i, ...]} or {"sphere": [x, y, z, r]}, ...].
  /// Point indices are checked against the cloud once it is loaded.
  std::vector<core::Hole> holes;
};

/// The holes as a session's `completion.holes` array (painted holes without points are left out).
[[nodiscard]] QJsonArray sessionHolesJson(const std::vector<core::Hole>& holes);

/// Parses the session `bytes` read from `path`. Throws InputError "PATH: what was expected" for anything that is
/// not a version-1 session: not JSON, another format, unknown parameters or values of the wrong type, a malformed
/// inline skeleton, inconsistent inputs. Whether the input files exist is left to the caller.
[[nodiscard]] SessionFile parseSessionFile(const QByteArray& bytes, const QString& path);

}  // namespace symskel::gui
