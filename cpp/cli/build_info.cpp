#include "cli/build_info.h"

#include "bvhlab_git_commit.h"

namespace bvhlab::cli {

std::string_view build_version() {
  return BVHLAB_VERSION;
}

std::string_view build_commit() {
  return BVHLAB_GIT_COMMIT;
}

}  // namespace bvhlab::cli
