#pragma once
// Families of seeded scenes, chosen by name. Each sphere is made alone from (n, seed, i), as the
// counter-based splitmix64 allows, so a scene needs no memory until it is asked for and any
// part of it can be made on any thread: the 10^8-sphere runs never hold the scene itself.

#include <cstdint>
#include <span>
#include <string_view>

#include "bvhlab/scene/scene.h"

namespace bvhlab {

/* What a family's spheres depend on, worked out once per scene. */
struct SceneParams {
  uint64_t n;
  uint64_t seed;
  float radius; /* the uniform scene's r = 0.25 / cbrt(n), each family's base radius */
};

struct SceneFamily {
  std::string_view name;
  std::string_view description;
  Sphere (*sphere)(const SceneParams& p, uint64_t i);

  SceneParams params(uint64_t n, uint64_t seed) const { return {n, seed, uniform_radius(n)}; }
};

std::span<const SceneFamily> scene_families();
/* The family with this name, or nullptr; "uniform" is the homework's. */
const SceneFamily* find_scene_family(std::string_view name);

/* All n spheres of a family's scene. */
Scene make_scene(const SceneFamily& family, uint64_t n, uint64_t seed = kDefaultSeed);

}  // namespace bvhlab
