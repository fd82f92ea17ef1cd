// vs-dbc: prints the DBC file of vservo's CAN message catalogue (the checked-in docs/vservo.dbc is
// its output), or the worst-case bus-load table of docs/protocol.md.
#include <cstdio>
#include <cstring>

#include "vservo/host/dbc_writer.hpp"

namespace {
void usage(std::FILE* to) {
  std::fprintf(to,
               "usage: vs-dbc [--bus-load | --markdown | --example-log]\n"
               "  prints the DBC file of the vservo CAN protocol on standard output\n"
               "  --bus-load     print the worst-case bus load at 1 Mbit/s per mode and rate instead\n"
               "  --markdown     print the message tables of docs/protocol.md\n"
               "  --example-log  print a candump log of one sample of every message, with the values\n"
               "                 of each frame in a comment line before it\n");
}
}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
    usage(stdout);
    return 0;
  }
  if (argc == 2 && std::strcmp(argv[1], "--bus-load") == 0) {
    std::fputs(vservo::bus_load_table().c_str(), stdout);
    return 0;
  }
  if (argc == 2 && std::strcmp(argv[1], "--markdown") == 0) {
    std::fputs(vservo::catalogue_markdown().c_str(), stdout);
    return 0;
  }
  if (argc == 2 && std::strcmp(argv[1], "--example-log") == 0) {
    std::fputs(vservo::example_log().c_str(), stdout);
    return 0;
  }
  if (argc != 1) {
    std::fprintf(stderr, "vs-dbc: unexpected argument '%s'\n", argv[1]);
    usage(stderr);
    return 2;
  }
  std::fputs(vservo::catalogue_dbc().c_str(), stdout);
  return 0;
}
