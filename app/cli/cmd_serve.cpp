// SPDX-License-Identifier: AGPL-3.0-or-later
// `splinewave serve DIR [--bind ADDR] [--port N] [--max-jobs N] [--cache-dir D] [--exit-after S]`:
// serves the .swv streams of DIR over HTTP with byte ranges, and region-of-interest streams
// compressed on request (GET /roi/NAME?cx=..&cy=..&rx=..&ry=..) — the server of paper §1 Fig. 2.
// The server logic is core/src/net/swv_server.cpp; this file only reads options and waits.
#include "cli_commands.hpp"

#include "splinewave/net/swv_server.hpp"

#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <memory>
#include <thread>

namespace splinewave::cli {

namespace {

std::atomic<bool> g_stop{false};
extern "C" void onSignal(int) { g_stop = true; }

struct ServeCliOptions {
  net::ServeOptions serve;
  double exitAfter = 0;
};

void runServe(const ServeCliOptions& o) {
  net::SwvServer server(o.serve);
  server.start();
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  const std::string host = o.serve.bind.find(':') != std::string::npos ? "[" + o.serve.bind + "]" : o.serve.bind;
  std::cout << "splinewave serve: http://" << host << ":" << server.port() << "/ serving " << o.serve.dir << std::endl;
  const auto start = std::chrono::steady_clock::now();
  while (!g_stop) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (o.exitAfter > 0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > o.exitAfter) break;
  }
  server.stop();
}

Registrar registerServe([](CLI::App& app) {
  auto o = std::make_shared<ServeCliOptions>();
  CLI::App* cmd = app.add_subcommand("serve", "Serve the .swv streams of a folder over HTTP (ranges, regions of interest)");
  cmd->add_option("dir", o->serve.dir, "Folder of .swv streams (and the grids they came from, for /roi/)")->required();
  cmd->add_option("--bind", o->serve.bind, "Address to listen on (IPv4 or IPv6 literal)")->default_val("127.0.0.1");
  cmd->add_option("--port", o->serve.port, "TCP port (0 = any free port, printed on start)")->default_val(8080)->check(CLI::Range(0, 65535));
  cmd->add_option("--max-jobs", o->serve.maxJobs, "Region-of-interest compressions queued or running at once (more: 429)")
      ->default_val(4)
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--cache-dir", o->serve.cacheDir, "Where region-of-interest streams are stored (default DIR/.splinewave-roi)");
  cmd->add_option("--timeout", o->serve.connectionTimeoutS, "Idle connection timeout in seconds (slow clients)")
      ->default_val(30)
      ->check(CLI::Range(1, 3600));
  cmd->add_option("--exit-after", o->exitAfter, "Stop after this many seconds (tests, demos); default: until Ctrl-C");
  cmd->callback([o] { runServe(*o); });
});

} // namespace

} // namespace splinewave::cli
