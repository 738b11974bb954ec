// adit: the command-line front end. All logic lives in the engine and in app/adit.
#include <iostream>

#include "app/adit/commands.hpp"

int main(int argc, char** argv) { return adit::cli::runCli(argc, argv, {std::cout, std::cerr}); }
