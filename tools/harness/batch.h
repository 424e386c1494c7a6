// --batch support shared by fixel-sim, fixel-ref and fixel-compare: OpenImageIO pulls in
// ~260 shared libraries (about 0.3 s of start-up per process), so the conformance
// runner hands each process many files.
//
// In batch mode a tool reads lines "FILE<TAB>DIR" (fixel-compare: "FILE<TAB>DIR<TAB>JSON")
// from stdin, handles them one after another and prints one status line per file:
//   ok<TAB>FILE                  or   error<TAB>FILE<TAB>MESSAGE
// plus any number of  warning<TAB>FILE<TAB>MESSAGE  lines before it.  Newlines in
// messages are written as "\n".  The exit status is 1 when any file failed.
#ifndef FIXEL_TOOLS_BATCH_H
#define FIXEL_TOOLS_BATCH_H

#include <cstdio>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace batch {

inline std::string escape(const std::string &s) {
    std::string o;
    for (char c : s) {
        if (c == '\n')
            o += "\\n";
        else if (c == '\t')
            o += ' ';
        else
            o += c;
    }
    return o;
}

inline void status(const char *kind, const std::string &file, const std::string &msg) {
    if (msg.empty())
        std::printf("%s\t%s\n", kind, file.c_str());
    else
        std::printf("%s\t%s\t%s\n", kind, file.c_str(), escape(msg).c_str());
    std::fflush(stdout);
}

// Runs fn(fields, err, warnings) for every stdin line; returns the exit status.
inline int run(const std::function<bool(const std::vector<std::string> &, std::string &,
                                        std::vector<std::string> &)> &fn) {
    std::string line;
    int status_code = 0;
    while (std::getline(std::cin, line)) {
        if (line.empty()) continue;
        std::vector<std::string> fields;
        std::stringstream ss(line);
        std::string f;
        while (std::getline(ss, f, '\t')) fields.push_back(f);
        std::string err;
        std::vector<std::string> warnings;
        bool ok = fn(fields, err, warnings);
        for (const std::string &w : warnings) status("warning", fields[0], w);
        status(ok ? "ok" : "error", fields[0], ok ? "" : err);
        if (!ok) status_code = 1;
    }
    return status_code;
}

}  // namespace batch

#endif
