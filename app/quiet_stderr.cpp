#include "quiet_stderr.h"

#include <atomic>
#include <cstdio>
#include <fcntl.h>
#include <unistd.h>

namespace ks::app {

namespace {

std::atomic<int> g_realStderr{STDERR_FILENO};
static_assert(std::atomic<int>::is_always_lock_free);

} // namespace

QuietStderr::QuietStderr()
{
    std::fflush(stderr);
    const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (null < 0)
        return;
    m_saved = ::fcntl(STDERR_FILENO, F_DUPFD_CLOEXEC, 3);
    if (m_saved >= 0 && ::dup2(null, STDERR_FILENO) >= 0)
        g_realStderr.store(m_saved);
    ::close(null);
}

QuietStderr::~QuietStderr()
{
    if (m_saved < 0)
        return;
    std::fflush(stderr);
    ::dup2(m_saved, STDERR_FILENO);
    g_realStderr.store(STDERR_FILENO);
    ::close(m_saved);
}

int QuietStderr::realStderr()
{
    return g_realStderr.load();
}

} // namespace ks::app
