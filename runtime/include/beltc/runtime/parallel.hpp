// Independent tasks (the operating points of a sweep, the conditions of a
// test rig) on several threads, their results taken in order: what the user
// sees does not depend on the number of threads.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

namespace beltc::rt {

// How many threads for `tasks` tasks: `jobs` if positive, else one per
// processor this process may run on (its affinity mask); never more than
// `maxWorkers` or the tasks, never fewer than one.
int workerCount(int jobs, std::size_t tasks, int maxWorkers);

// Runs task(k, worker) for k = 0, 1, ..., count - 1 on `workers` threads
// (`worker`, 0 .. workers - 1, is the index of the thread running it: each
// thread has resources of its own), and commit(k) on the calling thread for
// k in increasing order, each as soon as task k and every task before it are
// done. A task or a commit that returns false lets no further task start
// (those running finish; commits stop at the first task not run or refused).
// With one worker, or if no thread can be started, everything runs on the
// calling thread, one task after another. Returns false if a commit refused.
// Tasks must not throw.
bool runInOrder(std::size_t count, int workers, const std::function<bool(std::size_t, int)>& task,
                const std::function<bool(std::size_t)>& commit);

// Inside a catch block: "internal error: " and what the exception says, for
// a task that must report its failure instead of throwing.
std::string internalError();

}  // namespace beltc::rt
