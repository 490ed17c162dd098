// One participant of the linear network problem (LinearNetwork.hpp) as a program, for the tests
// that couple three processes over sockets and MPI:
//   linear-network-participant chain|star|multi <participant> <config> [die-in-window]
// prints "HISTORY <edge> <values...>" per received edge; with die-in-window it ends abruptly
// there (no finalize, no destructors), as a crashed solver does.
#include "LinearNetwork.hpp"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s chain|star|multi <participant> <config> [die-in-window]\n",
                 argv[0]);
    return 2;
  }
  namespace net = tether::testing::network;
  const int die = argc > 4 ? std::atoi(argv[4]) : 0;
  try {
    const net::Network n = net::named(argv[1]);
    const net::Histories h = net::participate(n, argv[2], argv[3], die);
    for (const auto& [edge, values] : h) {
      std::printf("HISTORY %s", edge.c_str());
      for (double v : values)
        std::printf(" %.17g", v);
      std::printf("\n");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ERROR %s\n", e.what());
    std::fflush(nullptr);
    if (die > 0)
      std::_Exit(3); // the crash: no clean close of any channel
    return 1;
  }
  return 0;
}
