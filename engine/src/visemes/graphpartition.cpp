// Graph clustering through METIS 5 (§4.3; the paper used CLUTO's graph method [Kar02],
// which partitions a nearest-neighbour graph with a min-cut partitioner of the same family).

#include <dv/visemes/clustering.h>

#include <dv/core/error.h>

#include "metisprocess.h"

#include <metis.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <semaphore>

#include <cmath>
#include <mutex>
#include <limits>
#include <type_traits>

namespace dv::visemes {

static_assert(std::is_same_v<idx_t, std::int32_t> || std::is_same_v<idx_t, std::int64_t>,
              "METIS's idx_t is a 32- or 64-bit integer");

std::vector<std::int64_t> Clustering::sizes() const
{
    std::vector<std::int64_t> s(static_cast<std::size_t>(clusters), 0);
    for (std::int32_t l : labels)
        ++s[static_cast<std::size_t>(l)];
    return s;
}

bool GraphClusterOptions::isValid(std::string *error) const
{
    auto fail = [&](const char *m) {
        if (error)
            *error = m;
        return false;
    };
    if (clusters < 1)
        return fail("the number of clusters must be at least 1");
    if (!(imbalance >= 1.001 && imbalance <= 100))
        return fail("the imbalance must lie in 1.001 ... 100");
    if (cuts < 1)
        return fail("the number of cuts must be at least 1");
    if (seed < 0)
        return fail("the seed must not be negative");
    return true;
}

namespace {

// Checks the options and the graph; the clustering's fields but the labels filled in.
Clustering prepare(const SimilarityGraph &graph, const GraphClusterOptions &options)
{
    std::string why;
    if (!options.isValid(&why))
        throw Error("graph clustering: " + why);
    const std::size_t n = graph.vertices();
    if (n == 0)
        throw Error("graph clustering: the graph is empty");
    if (static_cast<std::size_t>(options.clusters) > n)
        throw Error("graph clustering: " + std::to_string(options.clusters) + " clusters need at least as many gestures (" +
                    std::to_string(n) + ")");
    Clustering c;
    c.clusters = options.clusters;
    c.method = options.recursive ? "metis-recursive" : "metis-kway";
    c.labels.assign(n, 0);
    return c;
}

// One METIS call: part[] and the edge cut, or METIS's error code.
int runMetis(const SimilarityGraph &graph, const GraphClusterOptions &options, std::vector<idx_t> &part, idx_t &edgecut)
{
    const std::size_t n = graph.vertices();
    // METIS takes non-const pointers but does not write the graph.
    std::vector<idx_t> xadj(graph.offsets.begin(), graph.offsets.end());
    std::vector<idx_t> adjncy(graph.adjacency.begin(), graph.adjacency.end());
    std::vector<idx_t> adjwgt(graph.weights.begin(), graph.weights.end());
    part.assign(n, 0);
    idx_t nvtxs = static_cast<idx_t>(n), ncon = 1, nparts = options.clusters;
    edgecut = 0;

    idx_t opts[METIS_NOPTIONS];
    METIS_SetDefaultOptions(opts);
    opts[METIS_OPTION_OBJTYPE] = METIS_OBJTYPE_CUT; // min edge cut, as CLUTO's graph method
    opts[METIS_OPTION_NUMBERING] = 0;
    opts[METIS_OPTION_SEED] = options.seed;
    opts[METIS_OPTION_NCUTS] = options.cuts;
    opts[METIS_OPTION_UFACTOR] = static_cast<idx_t>(std::lround(1000.0 * (options.imbalance - 1.0)));
    return options.recursive
               ? METIS_PartGraphRecursive(&nvtxs, &ncon, xadj.data(), adjncy.data(), nullptr, nullptr, adjwgt.data(),
                                          &nparts, nullptr, nullptr, opts, &edgecut, part.data())
               : METIS_PartGraphKway(&nvtxs, &ncon, xadj.data(), adjncy.data(), nullptr, nullptr, adjwgt.data(),
                                     &nparts, nullptr, nullptr, opts, &edgecut, part.data());
}

void finish(Clustering &c, int rc, const std::vector<idx_t> &part, idx_t edgecut)
{
    if (rc != METIS_OK)
        throw Error(std::string("graph clustering: METIS failed (") +
                    (rc == METIS_ERROR_INPUT    ? "invalid input"
                     : rc == METIS_ERROR_MEMORY ? "out of memory"
                                                : "error") +
                    ")");
    for (std::size_t i = 0; i < c.labels.size(); ++i) {
        if (part[i] < 0 || part[i] >= c.clusters)
            throw Error("graph clustering: METIS returned an out-of-range part");
        c.labels[i] = static_cast<std::int32_t>(part[i]);
    }
    c.edgeCut = edgecut;
}

bool writeAll(int fd, const void *data, std::size_t bytes)
{
    const char *p = static_cast<const char *>(data);
    while (bytes > 0) {
        const ssize_t w = ::write(fd, p, bytes);
        if (w < 0 && errno == EINTR)
            continue;
        if (w <= 0)
            return false;
        p += w;
        bytes -= static_cast<std::size_t>(w);
    }
    return true;
}

} // namespace

Clustering partitionGraph(const SimilarityGraph &graph, const GraphClusterOptions &options)
{
    Clustering c = prepare(graph, options);
    if (options.clusters == 1) {
        c.edgeCut = 0;
        return c;
    }
    // One METIS call at a time: two at once on different threads give other partitions
    // than either alone (tests/engine/visemes: ConcurrentPartitionsEqualSerialOnes). METIS
    // 5.1 draws its random numbers from GKlib's one process-wide generator, which it seeds
    // at the start of each call, so concurrent calls draw from each other's sequence.
    static std::mutex metisMutex;
    std::vector<idx_t> part;
    idx_t edgecut = 0;
    int rc = 0;
    {
        std::lock_guard<std::mutex> lock(metisMutex);
        rc = runMetis(graph, options, part, edgecut);
    }
    finish(c, rc, part, edgecut);
    return c;
}

namespace detail {

Clustering partitionGraphInChild(const SimilarityGraph &graph, const GraphClusterOptions &options,
                                 const std::atomic<bool> *stop)
{
    if (stop && stop->load())
        throw Cancelled();
#if defined(__SANITIZE_ADDRESS__)
    // AddressSanitizer's allocator (GCC 12) is not fork-safe: a child forked while another
    // thread holds its lock waits for it forever (seen in METIS's first malloc). Under ASan
    // the partitions are computed here, taking turns; glibc's malloc is safe across fork.
    return partitionGraph(graph, options);
#endif
    Clustering c = prepare(graph, options);
    if (options.clusters == 1) {
        c.edgeCut = 0;
        return c;
    }
    // At most this many children at once: each holds a copy of the graph and METIS's own
    // work space, so a machine with many cores must not start one per core.
    static std::counting_semaphore<kMaxMetisChildren> slots(kMaxMetisChildren);
    slots.acquire();
    struct Release
    {
        ~Release() { slots.release(); }
    } release;
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0)
        return partitionGraph(graph, options); // no pipe: in this process, taking turns
    const pid_t pid = ::fork();
    if (pid < 0) {
        // No process to be had (a process limit, or memory under strict overcommit): the
        // same partition in this process, taking turns with the other calls.
        ::close(fds[0]);
        ::close(fds[1]);
        return partitionGraph(graph, options);
    }
    if (pid == 0) {
        // The child: only this thread exists here. It runs METIS on its copy of the graph,
        // writes the result and leaves without running any destructor or atexit handler.
        // Every other descriptor closed, among them other threads' pipes to their own
        // children, whose end of file would otherwise wait for this process too.
        const unsigned out = static_cast<unsigned>(fds[1]);
        const bool closed = (out == 0 || ::close_range(0, out - 1, 0) == 0) && ::close_range(out + 1, ~0U, 0) == 0;
        if (!closed) { // kernels before 5.9 have no close_range
            const long most = std::min(::sysconf(_SC_OPEN_MAX), 65536L);
            for (long fd = 0; fd < most; ++fd) {
                if (fd != fds[1])
                    ::close(static_cast<int>(fd));
            }
        }
        std::vector<idx_t> part;
        idx_t edgecut = 0;
        std::int32_t rc = METIS_ERROR;
        try {
            rc = runMetis(graph, options, part, edgecut);
        } catch (...) {
            rc = METIS_ERROR_MEMORY;
        }
        const std::int64_t cut = edgecut;
        bool ok = writeAll(fds[1], &rc, sizeof rc) && writeAll(fds[1], &cut, sizeof cut);
        if (ok && rc == METIS_OK)
            ok = writeAll(fds[1], part.data(), part.size() * sizeof(idx_t));
        ::_exit(ok ? 0 : 1);
    }
    ::close(fds[1]);
    // Read the answer, polling so that a stop request can kill the child: METIS itself
    // cannot be asked to stop.
    std::vector<char> bytes;
    bool killed = false;
    for (;;) {
        pollfd p{fds[0], POLLIN, 0};
        const int ready = ::poll(&p, 1, stop ? 50 : -1);
        if (ready < 0 && errno != EINTR)
            break;
        if (stop && stop->load()) {
            ::kill(pid, SIGKILL);
            killed = true;
            break;
        }
        if (ready <= 0)
            continue;
        char buf[65536];
        const ssize_t r = ::read(fds[0], buf, sizeof buf);
        if (r < 0 && errno == EINTR)
            continue;
        if (r <= 0)
            break; // end of the answer (or of the child)
        bytes.insert(bytes.end(), buf, buf + r);
    }
    ::close(fds[0]);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (killed)
        throw Cancelled();
    std::int32_t rc = 0;
    std::int64_t cut = 0;
    std::vector<idx_t> part(c.labels.size());
    const std::size_t head = sizeof rc + sizeof cut;
    bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && bytes.size() >= head;
    if (ok) {
        std::memcpy(&rc, bytes.data(), sizeof rc);
        std::memcpy(&cut, bytes.data() + sizeof rc, sizeof cut);
        ok = rc != METIS_OK ? bytes.size() == head : bytes.size() == head + part.size() * sizeof(idx_t);
        if (ok && rc == METIS_OK)
            std::memcpy(part.data(), bytes.data() + head, part.size() * sizeof(idx_t));
    }
    if (!ok)
        throw Error(WIFSIGNALED(status) ? "graph clustering: the METIS process was killed by signal " +
                                              std::to_string(WTERMSIG(status))
                                        : std::string("graph clustering: the METIS process failed"));
    finish(c, rc, part, static_cast<idx_t>(cut));
    return c;
}

} // namespace detail

} // namespace dv::visemes
