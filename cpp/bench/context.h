#pragma once
// The context every results file carries, so that no number is read without knowing where it
// came from: commit, compiler and flags, CPU, scene rule, seed, image size, experiment.

#include <string>
#include <string_view>

namespace bvhlab::bench {

/* The experiment's name as this build's results give it: with the suffix of a copy of the
   library built with other flags (bench_homework_table_o2's "_o2", experiments/o2/). */
std::string experiment_name(std::string_view experiment);

/* Adds the context keys to Google Benchmark's JSON "context" object. */
void add_context(std::string_view experiment);

/* The source tree's commit ("<sha>" or "<sha>-dirty"), or "unknown" where git cannot tell. */
std::string git_commit();

/* The compiler, "g++ <version>". */
std::string compiler();

/* The flags the compiler got for the experiments' code, as compile_commands.json has them but
   for file names and definitions. */
std::string compiler_flags();

/* The "model name" of /proc/cpuinfo. */
std::string cpu_model();

}  // namespace bvhlab::bench
