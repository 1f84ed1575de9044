// versor: the command-line face of the engine. Sub-commands grow with the issues (run, render, eval,
// table, check, devices); today: tour.
#include <CLI/CLI.hpp>
#include <iostream>

#include "tour.hpp"

int main(int argc, char** argv) {
  CLI::App app{"versor — conformal geometric algebra engine and performance server"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "versor 0.1.0");
  auto* tour = app.add_subcommand("tour", "print worked examples of the algebra (thesis sections 2-3), checked");
  CLI11_PARSE(app, argc, argv);
  if (*tour) return versor::app::run_tour(std::cout) == 0 ? 0 : 1;
  return 0;
}
