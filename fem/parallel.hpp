#pragma once
// A deterministic parallel loop: every index runs exactly once, each writes only its own results,
// and the caller combines them in index order afterwards, so the outcome does not depend on the
// number of threads or on their timing.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <system_error>
#include <thread>
#include <vector>

namespace slosh::fem {

/// Runs task(i) for i = 0 .. count - 1 on up to `threads` threads (the caller's included). When
/// tasks throw, the exception of the lowest index is rethrown after every task has finished.
template <class Task> void parallel_for(std::size_t count, int threads, Task task) {
    std::vector<std::exception_ptr> failed(count);
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
        for (std::size_t i; (i = next++) < count;) {
            try {
                task(i);
            } catch (...) {
                failed[i] = std::current_exception();
            }
        }
    };
    const std::size_t pool_size =
        std::min<std::size_t>(count, static_cast<std::size_t>(std::max(threads, 1)));
    std::vector<std::thread> pool;
    pool.reserve(pool_size);
    // A thread the system refuses (EAGAIN: thread or address-space limit) is not an error: the
    // threads started and the caller's do every task, with the same results.
    for (std::size_t t = 1; t < pool_size; ++t) {
        try {
            pool.emplace_back(worker);
        } catch (const std::system_error&) {
            break;
        }
    }
    worker();
    for (auto& t : pool)
        t.join();
    for (const auto& f : failed)
        if (f)
            std::rethrow_exception(f);
}

} // namespace slosh::fem
