#pragma once
// Per-thread scratch memory for kernels and models, so evaluating them allocates nothing once
// warm. Frames nest (a kernel calls a model that calls a dynamics routine): each Scratch
// object takes arrays from the thread's arena and gives them back when it goes out of scope.
// Arrays never move while their frame lives: the arena grows by adding blocks.

#include <algorithm>
#include <cstddef>
#include <memory>
#include <vector>

namespace gaitopt {

template <class S>
class ScratchArena {
 public:
  struct Mark {
    std::size_t block = 0, offset = 0;
  };

  static ScratchArena& local() {
    thread_local ScratchArena arena;
    return arena;
  }

  Mark mark() const { return top_; }
  void release(Mark m) { top_ = m; }

  /// n elements, set to zero, valid until the frame that took them is released.
  S* take(std::size_t n) {
    while (top_.block < blocks_.size() && top_.offset + n > blocks_[top_.block].size) {
      ++top_.block;  // skip the rest of a block too small for this request
      top_.offset = 0;
    }
    if (top_.block == blocks_.size()) {
      const std::size_t size = std::max<std::size_t>(kBlock, n);
      blocks_.push_back({std::make_unique<S[]>(size), size});
    }
    S* p = blocks_[top_.block].data.get() + top_.offset;
    top_.offset += n;
    std::fill(p, p + n, S(0.0));
    return p;
  }

 private:
  static constexpr std::size_t kBlock = 4096;
  struct Block {
    std::unique_ptr<S[]> data;
    std::size_t size;
  };
  std::vector<Block> blocks_;
  Mark top_;
};

/// A frame of scratch arrays: `S* a = scratch.take(n);`
template <class S>
class Scratch {
 public:
  Scratch() : arena_(ScratchArena<S>::local()), mark_(arena_.mark()) {}
  ~Scratch() { arena_.release(mark_); }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;

  S* take(std::size_t n) { return arena_.take(n); }

 private:
  ScratchArena<S>& arena_;
  typename ScratchArena<S>::Mark mark_;
};

}  // namespace gaitopt
