#pragma once
// The bumpsim command line: subcommands, and the one place that turns an
// error into "bumpsim: error: <one line>" and an exit status.
#include <functional>
#include <iosfwd>
#include <vector>

namespace CLI {
class App;
}

namespace bm::cli {

// A command that only some programs link: `bumpsim regress` lives in
// bumpsim-regress, which links the Verilated RTL, so that bumpsim itself
// builds without it. `add` registers the subcommand and returns a runner
// that is called when it was chosen; the runner returns false on a failure
// it has already reported (exit status 1).
using CommandRunner = std::function<bool(std::ostream& out, std::ostream& err)>;
using LinkedCommand = std::function<CommandRunner(CLI::App& app, CLI::App*& subcommand)>;

// Exit statuses: 0 success, 1 failure while running (bad file, bad scene),
// 2 bad usage (unknown option, malformed value). `regress` is the regress
// command when this program links it; without it, `regress` is listed in the
// help and says where it lives.
int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err,
        const LinkedCommand& regress = nullptr);

}  // namespace bm::cli
