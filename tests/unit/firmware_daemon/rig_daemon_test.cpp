// rigd in-process: the daemon with every driver simulated, a real UNIX socket in a temp
// directory, clients on this thread (or 20 threads). The simulated clock is driven by the
// daemon's capture coordinator, so a capture takes no real time beyond the store's fsyncs.
#include <doctest/doctest.h>

#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>
#include <boost/asio/io_context.hpp>
#include <boost/asio/local/stream_protocol.hpp>
#include <boost/asio/read_until.hpp>
#include <boost/asio/write.hpp>

#include <chrono>
#include <cstdio>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "daemon_test_support.hpp"
#include "rv/core/error.hpp"
#include "rv/firmware/control_client.hpp"
#include "rv/firmware/control_protocol.hpp"
#include "rv/firmware/rig_config.hpp"
#include "rv/firmware/rig_daemon.hpp"
#include "rv/firmware/session.hpp"
#include "scratch_dir.hpp"

namespace fw = rv::firmware;
namespace asio = boost::asio;
using nlohmann::json;

namespace {

using rv::test::RunningDaemon;

// A raw client: bytes in, lines out, to send what rigctl never would.
class RawClient {
 public:
  explicit RawClient(const std::filesystem::path& path) : socket_(io_) {
    socket_.connect(asio::local::stream_protocol::endpoint(path.string()));
  }
  void send(const std::string& bytes) { asio::write(socket_, asio::buffer(bytes)); }
  // The next line as JSON; nullopt at EOF.
  std::optional<json> read_reply() {
    boost::system::error_code error;
    const std::size_t n = asio::read_until(socket_, asio::dynamic_buffer(buffer_), '\n', error);
    if (error)
      return std::nullopt;
    json reply = json::parse(buffer_.substr(0, n - 1));
    buffer_.erase(0, n);
    return reply;
  }
  json ask(const json& request) {
    send(request.dump() + "\n");
    auto reply = read_reply();
    REQUIRE(reply.has_value());
    return *reply;
  }

 private:
  asio::io_context io_;
  asio::local::stream_protocol::socket socket_;
  std::string buffer_;
};

}  // namespace

TEST_CASE("rigd: status, fire gives a durable capture with 3 files, captures lists it") {
  rv::test::TempDir dir("rigd-fire");
  std::filesystem::path session_dir;
  {
    RunningDaemon daemon(dir);
    session_dir = daemon.session_dir();
    struct stat info {};
    REQUIRE(::stat(daemon.socket().c_str(), &info) == 0);
    CHECK((info.st_mode & 0777) == 0660);

    const json status = fw::send_control_request(daemon.socket(), {{"id", "s"}, {"cmd", "status"}});
    CHECK(status["ok"] == true);
    CHECK(status["id"] == "s");
    CHECK(status["rig"] == "sim");
    CHECK(status["ready"] == true);
    CHECK(status["captures"] == 0);

    const json fire = fw::send_control_request(daemon.socket(), {{"id", 2}, {"cmd", "fire"}});
    REQUIRE(fire["ok"] == true);
    CHECK(fire["capture"] == 1);
    CHECK(fire["state"] == "complete");
    CHECK(fire["verdict"] == "in_window");
    CHECK(fire["skew_ms"].get<double>() <= 35.0);
    CHECK(fire["flags"].empty());
    CHECK(fire["files"].size() == 3);

    const json captures =
        fw::send_control_request(daemon.socket(), {{"id", 3}, {"cmd", "captures"}});
    REQUIRE(captures["captures"].size() == 1);
    CHECK(captures["captures"][0]["state"] == "complete");
    CHECK(captures["captures"][0]["cameras"].size() == 3);

    const json cameras = fw::send_control_request(daemon.socket(), {{"id", 4}, {"cmd", "cameras"}});
    CHECK(cameras["cameras"].size() == 3);
    const json sensors = fw::send_control_request(daemon.socket(), {{"id", 5}, {"cmd", "sensors"}});
    CHECK(sensors["gnss"]["state"] == "absent");
  }
  // After the daemon stopped: the store agrees.
  fw::Session session = fw::Session::open(session_dir);
  CHECK(session.recovery().completed.empty());
  CHECK(session.recovery().incomplete.empty());
  const auto records = session.captures();
  REQUIRE(records.size() == 1);
  CHECK(records[0].state == fw::CaptureState::complete);
  REQUIRE(records[0].cameras.size() == 3);
  for (const auto& camera : records[0].cameras) {
    CHECK(camera.download_state == fw::DownloadState::stored);
    CHECK(camera.sync_ns.has_value());
  }
  CHECK(session.check_capture(records[0].id).empty());
}

TEST_CASE("rigd: a card camera is fired, not downloaded, and its image recorded on_card") {
  // The Nikon D1x of a field rig: libgphoto2 cannot talk to it, so the rig file says
  // driver = "card". rigd still wakes and releases it and sees its sync edge; the capture is
  // complete with two stored files and the third left on the card for rview ingest --card.
  rv::test::TempDir dir("rigd-card");
  std::filesystem::path session_dir;
  std::string card_id;
  {
    RunningDaemon daemon(dir, {}, [&](fw::RigConfig& rig) {
      for (auto& camera : rig.cameras) {
        if (camera.role != fw::CameraRole::range)
          continue;
        camera.driver = fw::CameraDriver::card;
        camera.serial = "5009213";
        card_id = camera.id;
      }
    });
    REQUIRE_FALSE(card_id.empty());
    session_dir = daemon.session_dir();
    const json status = fw::send_control_request(daemon.socket(), {{"id", 1}, {"cmd", "status"}});
    CHECK(status["ready"] == true);
    const json cameras = fw::send_control_request(daemon.socket(), {{"id", 2}, {"cmd", "cameras"}});
    bool listed = false;
    for (const auto& c : cameras["cameras"]) {
      if (c["id"] != card_id)
        continue;
      listed = true;
      CHECK(c["driver"] == "card");
      CHECK(c["serial"] == "5009213");
      CHECK(c["port"] == "card:" + card_id);
    }
    CHECK(listed);
    const json fire = fw::send_control_request(daemon.socket(), {{"id", 3}, {"cmd", "fire"}});
    REQUIRE(fire["ok"] == true);
    CHECK(fire["state"] == "complete");
    CHECK(fire["flags"].empty());
    CHECK(fire["files"].size() == 2);
    CHECK(fire["skew_ms"].get<double>() <= 35.0);  // its sync edge counts in the skew
  }
  fw::Session session = fw::Session::open(session_dir);
  const auto records = session.captures();
  REQUIRE(records.size() == 1);
  CHECK(records[0].state == fw::CaptureState::complete);
  for (const auto& camera : records[0].cameras) {
    CAPTURE(camera.camera_id);
    CHECK(camera.download_state ==
          (camera.camera_id == card_id ? fw::DownloadState::on_card : fw::DownloadState::stored));
    CHECK(camera.sync_ns.has_value());
  }
  CHECK(session.check_capture(records[0].id).empty());
}

TEST_CASE("rigd: bad lines get error replies and the connection stays usable") {
  rv::test::TempDir dir("rigd-bad");
  RunningDaemon daemon(dir);
  RawClient client(daemon.socket());
  for (const std::string line :
       {"nonsense", "{\"cmd\": 1}", "{\"id\": 1, \"cmd\": \"dance\"}", "[]", ""}) {
    CAPTURE(line);
    client.send(line + "\n");
    const auto reply = client.read_reply();
    REQUIRE(reply.has_value());
    CHECK((*reply)["ok"] == false);
    CHECK((*reply)["error"].is_string());
  }
  // Two requests in one write: two replies, in order.
  client.send("{\"id\":1,\"cmd\":\"status\"}\n{\"id\":2,\"cmd\":\"sensors\"}\n");
  CHECK((*client.read_reply())["id"] == 1);
  CHECK((*client.read_reply())["id"] == 2);
  CHECK(client.ask({{"id", 9}, {"cmd", "status"}})["ok"] == true);
}

TEST_CASE("rigd: a huge line is answered, that connection closed, the daemon stays up") {
  rv::test::TempDir dir("rigd-huge");
  RunningDaemon daemon(dir);
  RawClient client(daemon.socket());
  client.send(std::string(fw::kMaxControlLineBytes + 10, 'x'));
  const auto reply = client.read_reply();
  REQUIRE(reply.has_value());
  CHECK((*reply)["ok"] == false);
  CHECK((*reply)["error"].get<std::string>().find("longer than") != std::string::npos);
  CHECK_FALSE(client.read_reply().has_value());  // closed
  CHECK(fw::send_control_request(daemon.socket(), {{"id", 1}, {"cmd", "status"}})["ok"] == true);
}

TEST_CASE("rigd: 20 clients at once each get their own reply") {
  rv::test::TempDir dir("rigd-many");
  RunningDaemon daemon(dir);
  constexpr int kClients = 20;
  std::vector<std::unique_ptr<RawClient>> clients;
  for (int i = 0; i < kClients; ++i)
    clients.push_back(std::make_unique<RawClient>(daemon.socket()));
  auto command = [](int i) { return i % 7 == 0 ? "fire" : (i % 2 ? "status" : "captures"); };
  for (int i = 0; i < kClients; ++i)  // every request is in before any reply is read
    clients[static_cast<std::size_t>(i)]->send(json{{"id", i}, {"cmd", command(i)}}.dump() + "\n");
  int fires = 0;
  for (int i = 0; i < kClients; ++i) {
    const auto reply = clients[static_cast<std::size_t>(i)]->read_reply();
    REQUIRE(reply.has_value());
    CHECK((*reply)["id"] == i);
    CHECK((*reply)["ok"] == true);
    if (std::string(command(i)) == "fire") {
      ++fires;
      CHECK((*reply)["state"] == "complete");
    }
  }
  const json captures = fw::send_control_request(daemon.socket(), {{"id", 0}, {"cmd", "captures"}});
  CHECK(captures["captures"].size() == static_cast<std::size_t>(fires));
}

TEST_CASE("rigd: the shutdown command stops the daemon and removes the socket") {
  rv::test::TempDir dir("rigd-shutdown");
  RunningDaemon daemon(dir);
  const json reply = fw::send_control_request(daemon.socket(), {{"id", 1}, {"cmd", "shutdown"}});
  CHECK(reply["ok"] == true);
  daemon.join();
  CHECK_FALSE(std::filesystem::exists(daemon.socket()));
  CHECK_THROWS_AS(fw::send_control_request(daemon.socket(), {{"id", 2}, {"cmd", "status"}}),
                  rv::Error);
}

TEST_CASE("rigd: a second daemon on the same socket is refused") {
  rv::test::TempDir dir("rigd-twice");
  RunningDaemon daemon(dir);
  fw::DaemonOptions options;
  options.simulate = true;
  options.session_root = dir / "sessions2";
  options.socket = daemon.socket();
  options.handle_signals = false;
  CHECK_THROWS_WITH_AS(fw::RigDaemon(fw::load_rig_config(RV_RIGS_DIR "/sim.toml"), options),
                       doctest::Contains("another daemon is listening"), rv::Error);
  // Refused before any session was made (issue 22: it had left one with a daemon_started event).
  CHECK_FALSE(std::filesystem::exists(dir / "sessions2"));
}

TEST_CASE(
    "rigd: a start refused for its socket's group or a simulated sensor without --sim leaves no "
    "session") {
  rv::test::TempDir dir("rigd-refused");
  const auto start = [&](auto&& adjust_rig, bool simulate) {
    fw::RigConfig rig = fw::load_rig_config(RV_RIGS_DIR "/sim.toml");
    adjust_rig(rig);
    fw::DaemonOptions options;
    options.simulate = simulate;
    options.session_root = dir / "sessions";
    options.socket = dir / "rigd.sock";
    options.handle_signals = false;
    fw::RigDaemon daemon(std::move(rig), options);
  };
  CHECK_THROWS_WITH_AS(start([](fw::RigConfig& r) { r.control.group = "rv-no-such-group"; }, true),
                       doctest::Contains("'rv-no-such-group': no such group"), rv::Error);
  CHECK_THROWS_WITH_AS(start([](fw::RigConfig& r) { r.gnss.source = fw::GnssSource::sim; }, false),
                       doctest::Contains("a simulated GNSS receiver needs rigd --sim"), rv::Error);
  CHECK_THROWS_WITH_AS(start(
                           [](fw::RigConfig& r) {
                             r.gnss.source = fw::GnssSource::none;
                             r.met.source = fw::MetSource::sim;
                           },
                           false),
                       doctest::Contains("a simulated weather station needs rigd --sim"),
                       rv::Error);
  CHECK_FALSE(std::filesystem::exists(dir / "sessions"));
  CHECK_FALSE(std::filesystem::exists(dir / "rigd.sock"));
}

TEST_CASE(
    "rigd: out of file descriptors for a while, the control socket serves again once they are "
    "free") {
  // Issue 22: one failed accept() (EMFILE) stopped the control server for good while rigd went
  // on recording and answering the watchdog. Here the process's descriptor limit is lowered
  // until the clients' connections use it up, so the server's accept fails; the limit is then
  // restored and the clients leave, and a request must be answered (the client now has a
  // deadline, so a server that stopped accepting fails this test instead of hanging it).
  rv::test::TempDir dir("rigd-emfile");
  RunningDaemon daemon(dir);
  CHECK(fw::send_control_request(daemon.socket(), {{"id", 0}, {"cmd", "status"}})["ok"] == true);
  ::rlimit old{};
  REQUIRE(::getrlimit(RLIMIT_NOFILE, &old) == 0);
  std::size_t open_fds = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator("/proc/self/fd"))
    ++open_fds;
  ::rlimit low = old;
  low.rlim_cur = static_cast<rlim_t>(open_fds + 8);
  std::vector<int> clients;
  REQUIRE(::setrlimit(RLIMIT_NOFILE, &low) == 0);
  for (int i = 0; i < 64; ++i) {
    const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
    if (fd < 0)
      break;  // EMFILE on our side: the server's side is full too
    ::sockaddr_un address{};
    address.sun_family = AF_UNIX;
    std::snprintf(address.sun_path, sizeof address.sun_path, "%s", daemon.socket().c_str());
    if (::connect(fd, reinterpret_cast<const ::sockaddr*>(&address), sizeof address) != 0) {
      ::close(fd);
      break;
    }
    clients.push_back(fd);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the server meets EMFILE
  for (const int fd : clients)
    ::close(fd);
  REQUIRE(::setrlimit(RLIMIT_NOFILE, &old) == 0);
  CHECK(clients.size() > 0);
  const json reply = fw::send_control_request(daemon.socket(), {{"id", 1}, {"cmd", "status"}},
                                              std::chrono::milliseconds(5000));
  CHECK(reply["ok"] == true);
  MESSAGE("fault figures: descriptors used up by " << clients.size()
                                                   << " clients: the control socket served again");
}

TEST_CASE("rigctl's client gives up after its deadline when nobody accepts") {
  // A listening socket nobody accepts on (a daemon that stopped serving): the request must
  // end with one sentence within the deadline, not hang.
  rv::test::TempDir dir("rigctl-deadline");
  asio::io_context io;
  asio::local::stream_protocol::acceptor acceptor(
      io, asio::local::stream_protocol::endpoint((dir / "deaf.sock").string()));
  const auto start = std::chrono::steady_clock::now();
  CHECK_THROWS_WITH_AS(fw::send_control_request(dir / "deaf.sock", {{"id", 1}, {"cmd", "status"}},
                                                std::chrono::milliseconds(300)),
                       doctest::Contains("within 0.3 s"), rv::Error);
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(5));
}

TEST_CASE("rigd: a fire in flight when rigd is told to stop gets its reply") {
  // Issue 22: a fire during `rigctl shutdown` (6 of 6) or SIGTERM got "no reply … End of
  // file" though its capture was stored: the event loop ran out of work while the rig thread
  // made the reply (and a request sent but not yet read was cut off). Ten rounds: the fire is
  // sent, then the daemon is told to stop, then the reply is read.
  for (int round = 0; round < 10; ++round) {
    rv::test::TempDir dir("rigd-stop-fire-" + std::to_string(round));
    RunningDaemon daemon(dir);
    RawClient client(daemon.socket());
    client.send(json{{"id", 1}, {"cmd", "fire"}}.dump() + "\n");
    if (round % 2 == 1)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));  // read, in flight
    if (round % 4 < 2)
      daemon.stop();  // as SIGTERM does
    else
      (void)fw::send_control_request(daemon.socket(), {{"id", 2}, {"cmd", "shutdown"}});
    const std::optional<json> fired = client.read_reply();
    if (round % 4 >= 2)
      daemon.join();
    INFO("round " << round);
    REQUIRE(fired.has_value());
    CHECK(fired->value("ok", false));
    CHECK(fired->value("capture", json()).is_number());
  }
  MESSAGE(
      "fault figures: 10 fires in flight at a stop (5 SIGTERM-like, 5 shutdown): 10 answered, 0 "
      "lost");
}
