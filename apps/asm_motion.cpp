// asm-motion: the motion half (SPEC 5): grasps per part and context (issue 8), one planned motion (issue 9), Algorithm 2's
// motion section and the planner comparison of the report's Fig. 7 (issue 10); its subcommands
// live in motion_*.cpp behind apps/motion_commands.hpp.
#include <CLI/CLI.hpp>

#include <vector>

#include "apps/cli.hpp"
#include "apps/motion_commands.hpp"
#include "parallel/jobs.hpp"

int main(int argc, char** argv) {
  using namespace asmplan;
  const parallel::Session session(argc, argv);  // `data` distributes its plans under mpirun
  return cli::run("asm-motion", [&] {
    CLI::App app{"asm-motion: grasps, placements and contact motions of a product in its work cell (SPEC 5)"};
    app.require_subcommand(1);
    const std::vector<cli::Subcommand> commands = {cli::add_grasps_command(app), cli::add_plan_command(app),
                                                   cli::add_data_command(app), cli::add_compare_command(app)};
    if (!cli::parse(app, argc, argv)) return 0;
    for (const cli::Subcommand& command : commands)
      if (command.app->parsed()) return command.run();
    return 0;  // unreachable: require_subcommand(1) makes CLI11 reject a run without one
  });
}
