// The atomic, checked file outputs of output_file.h, in an object of their own so that
// programs without OpenImageIO (fixel-lightmap writes its PNGs through libpng) link them.
#include "output_file.h"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace outf {

namespace {

std::string failed(const std::string &path, int e) {
    errno = e;
    return path + ": " + std::strerror(e);
}

// Every byte of data to fd (short writes and EINTR retried).
bool write_all(int fd, const void *data, size_t n) {
    const char *p = static_cast<const char *>(data);
    while (n > 0) {
        ssize_t w = ::write(fd, p, n);
        if (w < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        if (w == 0) {
            errno = EIO;
            return false;
        }
        p += w;
        n -= static_cast<size_t>(w);
    }
    return true;
}

// The destination exists and is not a regular file (a device such as /dev/full, a
// FIFO): it cannot be replaced by a rename, so it is written in place, still checked.
bool is_special(const std::string &path) {
    struct stat st;
    return ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode);
}

bool write_in_place(const std::string &path, const void *data, size_t n, std::string &err) {
    int fd = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
    if (fd < 0) {
        err = failed(path, errno);
        return false;
    }
    if (!write_all(fd, data, n)) {
        int e = errno;
        ::close(fd);
        err = failed(path, e);
        return false;
    }
    if (::close(fd) != 0) {
        err = failed(path, errno);
        return false;
    }
    return true;
}

unsigned counter = 0;

// Writes the temporary file for dest; its name in tmp.
bool write_temp(const std::string &dest, const void *data, size_t n, std::string &tmp,
                std::string &err) {
    int fd = -1;
    for (int attempt = 0; attempt < 100 && fd < 0; attempt++) {
        tmp = dest + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
        fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd < 0 && errno != EEXIST) break;
    }
    if (fd < 0) {
        err = failed(dest, errno);
        return false;
    }
    bool ok = write_all(fd, data, n) && ::fsync(fd) == 0;
    int e = errno;
    if (::close(fd) != 0 && ok) {
        ok = false;
        e = errno;
    }
    if (!ok) {
        ::unlink(tmp.c_str());
        err = failed(dest, e);
        return false;
    }
    return true;
}

}  // namespace

bool write_atomic(const std::string &path, const void *data, size_t n, std::string &err) {
    Staged s;
    return s.stage(path, data, n, err) && s.commit(err);
}

bool Staged::stage(const std::string &path, const void *data, size_t n, std::string &err) {
    if (is_special(path)) {
        // nothing to rename: the device gets the bytes now (and reports its errors now)
        return write_in_place(path, data, n, err);
    }
    std::string tmp;
    if (!write_temp(path, data, n, tmp, err)) return false;
    for (Entry &e : files_) {
        if (e.dest == path) {
            ::unlink(e.tmp.c_str());
            e.tmp = tmp;
            return true;
        }
    }
    files_.push_back({tmp, path});
    return true;
}

bool Staged::commit(std::string &err) {
    bool ok = true;
    for (Entry &e : files_) {
        if (!ok) break;
        if (::rename(e.tmp.c_str(), e.dest.c_str()) != 0) {
            err = failed(e.dest, errno);
            ok = false;
            continue;
        }
        e.tmp.clear();
    }
    int saved = errno;
    discard();
    errno = saved;
    return ok;
}

void Staged::discard() {
    int saved = errno;
    for (const Entry &e : files_)
        if (!e.tmp.empty()) ::unlink(e.tmp.c_str());
    files_.clear();
    errno = saved;
}

}  // namespace outf
