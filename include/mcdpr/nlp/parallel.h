// SPDX-License-Identifier: BSD-3-Clause
// A Problem's blocks evaluated on several threads (Problem::set_block_runner).
#pragma once

#include <functional>
#include <thread>
#include <vector>

#include "mcdpr/nlp/problem.h"

namespace mcdpr::nlp {

// A runner that spreads the blocks of one evaluation over `threads` threads: the caller's and
// threads - 1 workers of its own. Each block is taken by whichever thread is free, so one costly
// block does not hold the others. threads <= 1 gives the empty runner (the blocks in order on the
// caller's thread). Copies share the workers; concurrent calls take turns.
//
// Why its own workers and not a TBB arena: a solver's evaluations come every 0.1-2 ms, each of
// 20-300 us of work, and a sleeping TBB worker took about 40 us a call to join (measured over a
// closed loop of replans: 1.28 x faster on two threads where the blocks' balance allows 2 x). These
// workers wait for the next evaluation spinning for 2 ms, then sleep; the spinning is what the
// second core does while the caller factors the KKT system.
BlockRunner ThreadedBlockRunner(int threads);

// `threads` when it is positive, else the cores available (at least 1): what a `threads` option
// of 0 means.
int ThreadsOrCores(int threads);

// Up to `count` threads running `body`: as many as the system lets the process start. A thread it
// refuses (an address-space or process limit) is not an error: the work goes to the threads that
// started, and to the caller's.
std::vector<std::thread> StartThreads(int count, const std::function<void()>& body);

}  // namespace mcdpr::nlp
