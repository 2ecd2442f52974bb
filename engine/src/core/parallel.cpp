#include "dv/core/parallel.h"

#include "dv/core/error.h"
#include "dv/core/progress.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace dv {

void parallelFor(std::size_t count, int threads, const std::function<void(std::size_t, const std::atomic<bool> &)> &work,
                 const std::function<bool(std::size_t done)> &poll)
{
    if (count == 0)
        return;
    const int n = std::min<int>(threads > 0 ? threads : int(std::max(1u, std::thread::hardware_concurrency())),
                                int(std::min<std::size_t>(count, 1024)));
    std::atomic<std::size_t> next{0};
    std::atomic<std::size_t> finished{0};
    std::atomic<bool> stop{false};
    std::mutex errorMutex;
    std::string firstError;
    bool failed = false;
    std::vector<std::thread> workers;
    workers.reserve(std::size_t(n));
    for (int t = 0; t < n; ++t) {
        workers.emplace_back([&] {
            for (;;) {
                const std::size_t i = next++;
                if (i >= count || stop)
                    return;
                try {
                    work(i, stop);
                } catch (const Cancelled &) {
                    return;
                } catch (const std::exception &e) {
                    std::lock_guard lock(errorMutex);
                    if (!failed) {
                        failed = true;
                        firstError = e.what();
                    }
                    stop = true;
                    return;
                }
                ++finished;
            }
        });
    }
    bool cancelled = false;
    while (finished < count && !stop) {
        if (poll && !poll(finished))
            cancelled = stop = true;
        else
            std::this_thread::sleep_for(std::chrono::milliseconds(30));
    }
    for (std::thread &w : workers)
        w.join();
    if (failed)
        throw Error(firstError);
    if (cancelled)
        throw Cancelled{};
}

} // namespace dv
