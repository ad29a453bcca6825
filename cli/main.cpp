#include <iostream>

#include "bm/cli/app.hpp"

int main(int argc, char** argv) { return bm::cli::run(argc, argv, std::cout, std::cerr); }
