#pragma once
// What a bvhlab-render run needs in memory, checked before any work: a run that cannot fit is
// refused in one line, not killed halfway.

#include <cstdint>

#include "render_request.h"

namespace bvhlab::cli {

/* Peak bytes a sphere while building the structure the request names. */
uint64_t bytes_per_sphere(const RenderRequest& r);

/* Throws a Failure with ExitCode::out_of_memory when the run needs more than is available. */
void check_render_memory(const RenderRequest& r);

}  // namespace bvhlab::cli
