#pragma once
// What every registry of variants (builders, scene families, traversals) does with its table.

#include <span>
#include <string_view>

namespace bvhlab {

/* The entry with this name, or nullptr. */
template <class Entry>
const Entry* find_named(std::span<const Entry> entries, std::string_view name) {
  for (const Entry& e : entries)
    if (e.name == name) return &e;
  return nullptr;
}

/* The first entry this CPU supports (entries are listed fastest first), else the last, which
   must be the portable one. */
template <class Entry>
const Entry& first_supported(std::span<const Entry> entries) {
  for (const Entry& e : entries)
    if (e.supported()) return e;
  return entries.back();
}

}  // namespace bvhlab
