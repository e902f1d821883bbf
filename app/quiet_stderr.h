#pragma once

namespace ks::app {

/// Sends file descriptor 2 to /dev/null for its lifetime. libpng (under QImageReader) prints
/// "libpng error: ..." straight to stderr, past any Qt message handler, before Qt reports the image
/// as unreadable; a command's stderr must hold only its own one-line error. Used around reading and
/// importing a document, where nothing of ours is printed.
class QuietStderr
{
public:
    QuietStderr();
    ~QuietStderr();
    QuietStderr(const QuietStderr&) = delete;
    QuietStderr& operator=(const QuietStderr&) = delete;

    /// Where our own messages go even while quiet (the real stderr); async-signal-safe.
    static int realStderr();

private:
    int m_saved = -1;
};

} // namespace ks::app
