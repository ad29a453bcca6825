#pragma once
// The bumpsim command line: subcommands, and the one place that turns an
// error into "bumpsim: error: <one line>" and an exit status.
#include <iosfwd>

namespace bm::cli {

// Exit statuses: 0 success, 1 failure while running (bad file, bad scene),
// 2 bad usage (unknown option, malformed value).
int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace bm::cli
