#include <CLI/CLI.hpp>

#include "apps/cli.hpp"

int main(int argc, char** argv) {
  return asmplan::cli::run("asm-relations", [&] {
    CLI::App app{"asm-relations: contacts, degree of constraint and removal directions of an assembly"};
    app.parse(argc, argv);
    return 0;
  });
}
