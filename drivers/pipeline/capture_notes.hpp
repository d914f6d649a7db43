// The bounded list of notes a decoder reports in CaptureInfo::notes (CaptureSource and the live
// decoder): a damaged or endless stream must not grow it without bound; the counters keep the
// full counts of what the notes are about.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace sextant::drivers::pipeline {

/// Notes kept at most; the last slot then says that further notes were suppressed.
inline constexpr std::size_t kMaxCaptureNotes = 32;

/// Appends `note` to `notes` while there is room; at the cap the last note becomes the
/// "suppressed" marker. Thread-safety: as `notes`.
inline void AddCaptureNote(std::vector<std::string>* notes, std::string note) {
  if (notes->size() < kMaxCaptureNotes) notes->push_back(std::move(note));
  if (notes->size() == kMaxCaptureNotes) notes->back() = "(further notes suppressed; see counters)";
}

}  // namespace sextant::drivers::pipeline
