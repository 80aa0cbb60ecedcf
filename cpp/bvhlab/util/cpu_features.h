#pragma once
// The instruction sets the SIMD kernels are compiled for, as function attributes, and whether
// this CPU has them (checked at run time, so a portable build still uses them).

namespace bvhlab {

#define BVHLAB_AVX2 __attribute__((target("avx2,fma,bmi,popcnt")))
#define BVHLAB_AVX512 __attribute__((target("avx2,fma,bmi,popcnt,avx512f,avx512vl")))

inline bool cpu_has_avx2() {
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
         __builtin_cpu_supports("bmi") && __builtin_cpu_supports("popcnt");
}
inline bool cpu_has_avx512() {
  return cpu_has_avx2() && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl");
}
/* For the portable kernels. */
inline bool cpu_has_any() {
  return true;
}

}  // namespace bvhlab
