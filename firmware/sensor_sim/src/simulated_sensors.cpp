#include "rv/firmware/sensor_sim/simulated_sensors.hpp"

#include <algorithm>
#include <system_error>

#include "rv/core/error.hpp"

namespace rv::firmware::sensor_sim {

namespace {

// Floor to a multiple of `period`: a 1 Hz receiver reports whole seconds.
std::int64_t floor_to(std::int64_t ms, std::int64_t period_ms) {
  const std::int64_t r = ms % period_ms;
  return ms - (r < 0 ? r + period_ms : r);
}

}  // namespace

SimulatedSensors::SimulatedSensors(std::unique_ptr<PtyStream> gnss, std::unique_ptr<PtyStream> met)
    : gnss_(std::move(gnss)), met_(std::move(met)) {
  if (gnss_)
    paths_.gnss = gnss_->link();
  if (met_)
    paths_.met = met_->link();
}

SimulatedSensors::~SimulatedSensors() {
  stop();
}

void SimulatedSensors::stop() {
  if (gnss_)
    gnss_->stop();
  if (met_)
    met_->stop();
}

std::unique_ptr<SimulatedSensors> start_simulated_sensors(boost::asio::io_context& io,
                                                          const RigConfig& config,
                                                          const std::filesystem::path& dir,
                                                          SimulatedSensorsOptions options) {
  const bool want_gnss = options.simulate_all || options.gnss_replay_log.has_value() ||
                         config.gnss.source == GnssSource::sim;
  const bool want_met = options.simulate_all || options.met_replay_log.has_value() ||
                        config.met.source == MetSource::sim;
  const std::optional<SimulatedPosition> position =
      options.position ? options.position : config.gnss.position;

  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error)
    throw rv::Error("cannot create the simulated sensor directory '" + dir.string() +
                    "': " + error.message());
  const UtcClock clock = options.utc_clock ? options.utc_clock : UtcClock(realtime_now_ms);

  std::unique_ptr<PtyStream> gnss;
  if (want_gnss) {
    LineGenerator generator;
    if (options.gnss_replay_log) {
      generator = make_replay_generator(*options.gnss_replay_log, options.gnss_replay);
    } else {
      if (!position)
        throw rv::Error("simulated GNSS receiver: the rig config '" + config.source_file.string() +
                        "' gives no position (sensors.gnss latitude_deg, longitude_deg, "
                        "height_m)");
      auto receiver = std::make_shared<NmeaReceiverSim>(*position, options.receiver);
      const std::int64_t period_ms = options.gnss_period.count();
      generator = [receiver, clock, period_ms] {
        return receiver->epoch(floor_to(clock(), std::max<std::int64_t>(period_ms, 1)));
      };
    }
    gnss = std::make_unique<PtyStream>(io,
                                       PtyStreamOptions{.link = dir / "gnss.tty",
                                                        .period = options.gnss_period,
                                                        .align_to_realtime = !options.utc_clock,
                                                        .drop_for = options.gnss_drop_for},
                                       std::move(generator));
  }

  std::unique_ptr<PtyStream> met;
  if (want_met && options.met_replay_log) {
    met = std::make_unique<PtyStream>(io,
                                      PtyStreamOptions{.link = dir / "met.tty",
                                                       .period = options.met_replay_period,
                                                       .align_to_realtime = !options.utc_clock,
                                                       .drop_for = options.met_drop_for},
                                      make_replay_generator(*options.met_replay_log));
  } else if (want_met) {
    WxtStationSimOptions station = options.station;
    if (position) {
      station.weather.latitude_deg = position->latitude_deg;
      station.weather.longitude_deg = position->longitude_deg;
    }
    auto wxt = std::make_shared<WxtStationSim>(station);
    met = std::make_unique<PtyStream>(
        io,
        PtyStreamOptions{.link = dir / "met.tty",
                         .period = options.met_period,
                         .drop_for = options.met_drop_for},
        [wxt, clock] { return std::vector<std::string>{wxt->composite_message(clock())}; });
  }

  auto sensors = std::make_unique<SimulatedSensors>(std::move(gnss), std::move(met));
  if (sensors->gnss())
    sensors->gnss()->start();
  if (sensors->met())
    sensors->met()->start();
  return sensors;
}

}  // namespace rv::firmware::sensor_sim
