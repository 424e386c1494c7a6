// Tool outputs written so that a failure never passes for success and never costs the
// files a run found (issue 17, T1 and T4).
//
// Every byte goes to a temporary file next to its destination (DEST.tmp-PID-N); each
// write(2), the fsync(2) and the close(2) are checked; only then is the temporary
// renamed over the destination (a destination that is a device or a FIFO, /dev/full
// say, is written in place instead: it cannot be renamed over).  The code is in
// tools/harness/output_file.cpp, which every writing tool links.  On any
// failure the temporary is removed, the destination is left as it was, the message is
// "DEST: strerror(errno)" and errno keeps the cause.
//
// A Staged set holds the outputs of one run: stage() writes each one's temporary,
// commit() renames them all into place once the whole run succeeded, and a set that is
// not committed removes its temporaries, so a run that fails half-way leaves every
// earlier output of the same names untouched.
#ifndef FIXEL_TOOLS_OUTPUT_FILE_H
#define FIXEL_TOOLS_OUTPUT_FILE_H

#include <cstddef>
#include <string>
#include <vector>

namespace outf {

// Writes n bytes to path atomically (above).
bool write_atomic(const std::string &path, const void *data, size_t n, std::string &err);
inline bool write_atomic(const std::string &path, const std::string &text, std::string &err) {
    return write_atomic(path, text.data(), text.size(), err);
}

class Staged {
public:
    Staged() = default;
    Staged(const Staged &) = delete;
    Staged &operator=(const Staged &) = delete;
    ~Staged() { discard(); }

    // Writes the temporary file of `path` (a path staged twice keeps the last bytes).
    bool stage(const std::string &path, const void *data, size_t n, std::string &err);
    bool stage(const std::string &path, const std::string &text, std::string &err) {
        return stage(path, text.data(), text.size(), err);
    }
    // Renames every staged file into place, in staging order.
    bool commit(std::string &err);
    // Removes the temporaries not yet committed.
    void discard();
    size_t size() const { return files_.size(); }

private:
    struct Entry {
        std::string tmp, dest;
    };
    std::vector<Entry> files_;
};

}  // namespace outf

#endif
