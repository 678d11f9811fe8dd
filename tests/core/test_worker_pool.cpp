// WorkerPool: every chunk runs exactly once per run, whatever the thread count, over many short runs (the
// hand-over between runs is where a pool loses or repeats work); a thread held up in its own block has the
// rest of that block taken by the others; the lowest chunk's exception is the one rethrown.
#include "core/WorkerPool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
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

// Each thread runs its own block of chunks first; if one is held up (a shared machine deschedules it), the
// others must take the rest of its block instead of waiting. Whichever thread runs chunk 0 waits there until
// every other chunk has run, which happens only if the other thread takes the rest of chunk 0's block
// (a timeout turns a pool that does not into a failure, not a hang).
TEST(WorkerPool, AHeldUpThreadsBlockIsTakenByTheOthers) {
  WorkerPool pool(2);
  for (int round = 0; round < 20; ++round) {
    constexpr int kChunks = 16;
    std::atomic<int> others{0};
    bool allRan = false;
    auto task = [&](int c) {
      if (c != 0) {
        others.fetch_add(1);
        return;
      }
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
      while (others.load() < kChunks - 1 && std::chrono::steady_clock::now() < deadline)
        std::this_thread::yield();
      allRan = others.load() == kChunks - 1;
    };
    pool.run(kChunks, task);
    EXPECT_TRUE(allRan) << "round " << round << ": " << others.load() << " of " << kChunks - 1
                        << " other chunks ran while chunk 0 was held up";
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
