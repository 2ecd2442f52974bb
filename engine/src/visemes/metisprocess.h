#pragma once
// METIS in a child process, so that partitions for several k run at once. METIS 5.1 draws
// its random numbers from one process-wide generator (see partitionGraph), so in one
// process its calls must take turns; a sweep's k values are independent, and a forked
// child has its own copy of the generator and of the graph (copy-on-write).

#include <dv/visemes/clustering.h>

#include <atomic>

namespace dv::visemes::detail {

// At most this many METIS children run at once (the others wait for a slot).
inline constexpr int kMaxMetisChildren = 8;

// The same partition as partitionGraph(graph, options), computed in a child process
// (fork; POSIX only). When `stop` becomes true the child is killed and Cancelled thrown.
// When no child can be started (no pipe, no process), and in AddressSanitizer builds
// (its allocator is not fork-safe), partitionGraph runs it here instead.
// Throws dv::Error as partitionGraph does, and when the child dies.
Clustering partitionGraphInChild(const SimilarityGraph &graph, const GraphClusterOptions &options,
                                 const std::atomic<bool> *stop = nullptr);

} // namespace dv::visemes::detail
