#pragma once
// What the CLI's long-running commands share about their own process: a
// stop request by SIGINT / SIGTERM, and its memory.

namespace autodrive::apps {

/// While alive, SIGINT and SIGTERM set a flag instead of killing (a second
/// signal kills as usual); at destruction both go back to the default
/// action. One at a time.
class StopOnSignal {
 public:
  StopOnSignal();
  ~StopOnSignal();
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;
  /// A signal arrived since construction.
  static bool requested() noexcept;
};

/// Peak resident memory of this process so far [MB] (getrusage).
double peak_rss_mb();

/// Resident memory now [MB] (/proc/self/statm), after handing the heap's
/// free pages back to the system (malloc_trim): the figure follows what is
/// still allocated, not what glibc keeps cached after a large planner search.
double trimmed_rss_mb();
/// What malloc has handed out and not had back (glibc's mallinfo2: arena and
/// mmapped blocks in use), in MB: grows with retained allocations, not with
/// the fragmentation that resident memory also shows.
double heap_in_use_mb();
/// The anonymous part of the resident memory (RssAnon in /proc/self/status,
/// after malloc_trim) [MB]: heap, stacks and anonymous mappings, without the
/// pages of the program's and its libraries' files, which grow as code paths
/// run for the first time.
double resident_anon_mb();

}  // namespace autodrive::apps
