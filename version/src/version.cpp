#include "symskel/version.h"

#include "symskel_revision.h"

namespace symskel {

std::string_view version() { return SYMSKEL_VERSION; }

std::string_view gitRevision() { return SYMSKEL_GIT_REVISION; }

std::string_view paperReference() {
  return "Wei Jiang, Kai Xu, Zhi-Quan Cheng, Hao Zhang, \"Skeleton-based intrinsic symmetry detection on point "
         "clouds\", Graphical Models 75(4), 2013";
}

}  // namespace symskel
