// Every divesim subcommand registers itself on the top-level CLI11 app; main.cpp calls each one (render
// and gui through the divesim-graphics module, which holds them: app/graphics_module.hpp).
#pragma once

#include <CLI/CLI.hpp>

namespace divesim::app {

void register_run(CLI::App& app);          // divesim run SCENARIO -o DIR
void register_scenarios(CLI::App& app);    // divesim scenarios
void register_render(CLI::App& app);       // divesim render SCENARIO -o DIR (the graphics module)
void register_compare(CLI::App& app);      // divesim compare SCENARIO --controllers a,b -o DIR
void register_controllers(CLI::App& app);  // divesim controllers [NAME]
void register_linearize(CLI::App& app);    // divesim linearize SCENARIO -o DIR
void register_sweep(CLI::App& app);        // divesim sweep SWEEP -o DIR [--shard K/N]; divesim sweep merge
void register_gui(CLI::App& app);          // divesim gui [SCENARIO] (the graphics module, DIVESIM_GUI)

}  // namespace divesim::app
