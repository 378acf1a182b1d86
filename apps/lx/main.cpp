#include <iostream>

#include "lx/cli.h"

int main(int argc, char** argv) { return lx::cli::run(argc, argv, std::cout, std::cerr); }
