#pragma once
// A small work queue for the engine's corpus-wide jobs (rendering the sample corpus,
// tracking every utterance): independent items spread over threads, with progress and
// cancellation on the calling thread.

#include <atomic>
#include <cstddef>
#include <functional>

namespace dv {

// Runs work(i, stop) once for every i in [0, count) on up to `threads` threads (0: one per
// core). The calling thread calls poll(done), `done` being the number of items finished,
// about every 30 ms until all are; when poll returns false, `stop` is set, the workers
// finish their current item (long items should check `stop`) and dv::Cancelled is thrown.
// The first exception a worker throws stops the others and is rethrown as dv::Error with
// its message; a dv::Cancelled thrown by work only ends that worker.
void parallelFor(std::size_t count, int threads, const std::function<void(std::size_t, const std::atomic<bool> &)> &work,
                 const std::function<bool(std::size_t done)> &poll = {});

} // namespace dv
