// A growable array in fixed-size chunks: growing never moves elements (references stay valid) and
// never holds more than one partly used chunk, where a std::vector may hold up to 2x its size.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace sextant::map {

/// Chunked array of default-constructible T. Thread-safety: like std::vector.
template <typename T, std::uint32_t kChunkBits = 10>
class ChunkedArray {
 public:
  static constexpr std::uint32_t kChunkSize = 1U << kChunkBits;

  T& operator[](std::uint32_t i) { return chunks_[i >> kChunkBits][i & (kChunkSize - 1)]; }
  const T& operator[](std::uint32_t i) const { return chunks_[i >> kChunkBits][i & (kChunkSize - 1)]; }
  std::uint32_t size() const { return size_; }

  /// Appends a default element; returns its index.
  std::uint32_t Grow() {
    if ((size_ & (kChunkSize - 1)) == 0) chunks_.push_back(std::make_unique<T[]>(kChunkSize));
    return size_++;
  }
  /// Heap bytes held.
  std::size_t Bytes() const {
    return chunks_.size() * kChunkSize * sizeof(T) + chunks_.capacity() * sizeof(std::unique_ptr<T[]>);
  }

 private:
  std::vector<std::unique_ptr<T[]>> chunks_;
  std::uint32_t size_ = 0;
};

}  // namespace sextant::map
