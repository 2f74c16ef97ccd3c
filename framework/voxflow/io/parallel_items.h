#pragma once
// Work on the items of a list (the slices of a series) on several threads,
// with the outcome a loop in order would have: when items fail, the error
// thrown is the one of the first failing item in list order, whichever
// thread met it first; the calling thread reports progress (the only one
// that calls back into the caller) and stops the work when that throws (a
// cancelled read).
#include <cstddef>
#include <functional>

namespace voxflow::io {

// Calls `work(i)` once for each i in [0, count), from up to
// std::thread::hardware_concurrency() threads (the calling one among them;
// no more threads than items). `progress(done)` runs on the calling thread
// before each item it takes, `done` being the items finished so far. Items
// are taken in increasing order, so when item i fails every item before it
// has been taken and the first failure in order is known once all threads
// are done; it is rethrown, as is what `progress` throws.
void forEachItem(std::size_t count, const std::function<void(std::size_t)>& work,
                 const std::function<void(std::size_t)>& progress);

}  // namespace voxflow::io
