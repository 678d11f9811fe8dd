// WorkerPool: every chunk runs exactly once per run, whatever the thread count, over many short runs (the
// hand-over between runs is where a pool loses or repeats work); the lowest chunk's exception is the one
// rethrown.
#include "engine/core/WorkerPool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

namespace pdamp {
namespace {

TEST(WorkerPool, EveryChunkRunsOncePerRun) {
  for (int threads : {1, 2, 3, 5}) {
    WorkerPool pool(threads);
    EXPECT_EQ(pool.threads(), threads);
    std::vector<std::atomic<int>> count(97);
    for (int round = 0; round < 2000; ++round) {
      const int chunks = 1 + round % 97;
      auto task = [&](int c) { count[static_cast<std::size_t>(c)].fetch_add(1); };
      pool.run(chunks, task);
    }
    // Chunk c takes part in the rounds whose chunk count exceeds c: exactly this many times.
    for (int c = 0; c < 97; ++c) {
      int expected = 0;
      for (int round = 0; round < 2000; ++round) expected += (1 + round % 97) > c;
      EXPECT_EQ(count[static_cast<std::size_t>(c)].load(), expected)
          << "chunk " << c << ", " << threads << " threads";
    }
  }
}

TEST(WorkerPool, LowestFailingChunkIsRethrown) {
  WorkerPool pool(3);
  for (int round = 0; round < 50; ++round) {
    std::atomic<int> ran{0};
    auto task = [&](int c) {
      ran.fetch_add(1);
      if (c % 7 == 3) throw std::runtime_error("chunk " + std::to_string(c));
    };
    try {
      pool.run(40, task);
      FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "chunk 3");
    }
    EXPECT_EQ(ran.load(), 40); // the other chunks still ran: the caller sees one consistent state
  }
}

} // namespace
} // namespace pdamp
