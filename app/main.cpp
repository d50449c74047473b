// The gaitopt command (app/cli.hpp). Users' solves take no test hooks.

#include "app/cli.hpp"

int main(int argc, char** argv) { return gaitopt_app::run_cli(argc, argv); }
