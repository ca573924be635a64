#include "commands.hpp"

int main(int argc, char** argv) { return gyrorig::app::run_cli(argc, argv); }
