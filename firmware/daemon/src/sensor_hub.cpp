#include "rv/firmware/sensor_hub.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <string_view>
#include <utility>

#include "rv/firmware/geodesy/geodesic_range.hpp"
#include "rv/firmware/geodesy/grid_reference.hpp"
#include "rv/firmware/geodesy/local_frame.hpp"
#include "rv/firmware/sensors/gpsd_json.hpp"
#include "rv/firmware/sensors/nmea_reader.hpp"
#include "rv/firmware/sensors/wxt_parser.hpp"
#include "rv/firmware/transport/gpsd_line_source.hpp"
#include "rv/firmware/transport/line_source.hpp"
#include "rv/firmware/transport/serial_line_source.hpp"

namespace rv::firmware {

namespace tr = transport;

struct SensorHub::Channel {
  HistorySensor sensor = HistorySensor::gnss;
  std::string label;        // "GNSS" or "met station"
  std::string source_name;  // as in the rig file
  std::string where;        // "gpsd at localhost:2947", "/dev/ttyUSB0", ...
  bool configured = false;
  std::int64_t stale_ns = 0;
  std::unique_ptr<tr::LineSource> link;
  std::unique_ptr<sensors::NmeaReader> nmea;
  std::unique_ptr<sensors::WxtParser> wxt;
  std::unique_ptr<sensors::GpsdJsonParser> gpsd;
  tr::LinkStatus link_status{};
  std::optional<std::int64_t> last_sample_ns;  // newest record of any kind
  std::optional<std::int64_t> last_good_ns;    // newest usable one (GNSS: with a position)
  std::optional<std::int64_t> first_good_in_gap_ns;
  bool gap_open = false;
  // Lines received, and how many since the newest record: a device that talks but is not
  // understood (a wrong baud rate, another protocol) is "garbled", not "stale".
  std::optional<std::int64_t> last_line_ns;
  std::uint64_t lines_since_sample = 0;
  // GNSS: jumps of the receiver's clock against the monotonic clock between timed fixes, and
  // the consistent fixes since the newest one (its times are suspect until kSteadyFixes).
  std::uint64_t time_jumps = 0;
  double last_jump_s = 0.0;
  std::uint64_t steady_since_jump = 0;
  // When the gap was seen open: a sample stamped before it (an epoch the NMEA reader held and
  // emits only when the next sentence comes) belongs before the outage and does not end it.
  std::int64_t gap_seen_ns = 0;
  std::int64_t started_ns = 0;

  const sensors::ParseCounters* counters() const {
    if (nmea)
      return &nmea->counters();
    if (wxt)
      return &wxt->counters();
    if (gpsd)
      return &gpsd->counters();
    return nullptr;
  }
};

namespace {

// A receiver's clock that runs ahead of the rig's monotonic clock by more than this between two
// timed fixes, or goes backwards, has jumped (a receiver keeps UTC to well under a millisecond;
// the fixes are stamped at arrival). Falling behind is not a jump: a serial stall delays the
// epochs and then delivers them in a burst, so the first after it has arrived late — and the
// burst's later ones, arriving together, each run ahead by about their 1 s spacing, below this.
constexpr double kTimeJumpS = 2.0;
// After a jump, this many consistent fixes in a row before the receiver's times are trusted.
constexpr std::uint64_t kSteadyFixes = 10;
// Lines since the newest record before a talking device counts as garbled.
constexpr std::uint64_t kGarbledLines = 3;

std::string seconds_text(std::int64_t ns) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f s", static_cast<double>(ns) / 1e9);
  return text;
}

nlohmann::json counters_json(const sensors::ParseCounters& counters) {
  std::uint64_t rejected = 0;
  for (const auto count : counters.rejected)
    rejected += count;
  return {{"lines", counters.lines},
          {"decoded", counters.decoded},
          {"ignored", counters.ignored},
          {"rejected", rejected},
          {"invalid_values", counters.invalid_values}};
}

nlohmann::json optional_json(const std::optional<double>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

}  // namespace

SensorHub::SensorHub(boost::asio::io_context& io, const RigConfig& config, SensorHubOptions options)
    : gnss_(std::make_unique<Channel>()),
      met_(std::make_unique<Channel>()),
      targets_(config.targets),
      options_(std::move(options)) {
  gnss_->sensor = HistorySensor::gnss;
  gnss_->label = "GNSS";
  gnss_->source_name = std::string(to_string(config.gnss.source));
  gnss_->stale_ns = options_.gnss_stale_ns;
  met_->sensor = HistorySensor::met;
  met_->label = "met station";
  met_->source_name = std::string(to_string(config.met.source));
  met_->stale_ns = options_.met_stale_ns;

  // Every line handler runs on the event loop and takes the lock around the parse, so the
  // records and the state are consistent for the rig thread's readers.
  auto status_handler = [this](Channel* channel) {
    return [this, channel](const tr::LinkStatus& status) {
      std::lock_guard lock(mutex_);
      channel->link_status = status;
    };
  };
  auto on_fix = [this](const sensors::GnssFix& fix) {
    pending_.fixes.push_back(fix);
    gnss_->last_sample_ns = fix.monotonic_ns;
    gnss_->lines_since_sample = 0;
    if (fix.utc_unix_ms && latest_timed_fix_ && latest_timed_fix_->utc_unix_ms) {
      const double utc_s =
          static_cast<double>(*fix.utc_unix_ms - *latest_timed_fix_->utc_unix_ms) / 1e3;
      const double monotonic_s =
          static_cast<double>(fix.monotonic_ns - latest_timed_fix_->monotonic_ns) / 1e9;
      if (utc_s - monotonic_s > kTimeJumpS || utc_s < 0.0) {
        ++gnss_->time_jumps;
        gnss_->last_jump_s = utc_s - monotonic_s;
        gnss_->steady_since_jump = 0;
        spdlog::warn("rigd: the GNSS receiver's clock jumped by {:+.1f} s against the rig's clock",
                     gnss_->last_jump_s);
      } else if (gnss_->time_jumps > 0) {
        ++gnss_->steady_since_jump;
      }
    }
    if (fix.utc_unix_ms)
      latest_timed_fix_ = fix;
    if (fix.has_position()) {
      latest_fix_ = fix;
      gnss_->last_good_ns = fix.monotonic_ns;
      if (gnss_->gap_open && !gnss_->first_good_in_gap_ns && fix.monotonic_ns >= gnss_->gap_seen_ns)
        gnss_->first_good_in_gap_ns = fix.monotonic_ns;
    }
  };
  auto on_met = [this](const sensors::MetSample& sample) {
    pending_.met.push_back(sample);
    met_->last_sample_ns = sample.monotonic_ns;
    met_->lines_since_sample = 0;
    met_->last_good_ns = sample.monotonic_ns;
    if (met_->gap_open && !met_->first_good_in_gap_ns && sample.monotonic_ns >= met_->gap_seen_ns)
      met_->first_good_in_gap_ns = sample.monotonic_ns;
  };
  auto on_pps = [this](const sensors::PpsSample& sample) {
    pending_.offsets.push_back(sample);
    latest_offset_ = sample;
  };
  auto serial = [&](Channel& channel, const std::string& device, int baud, auto&& feed) {
    channel.configured = true;
    channel.where = device;
    tr::SerialLineOptions serial_options;
    serial_options.device = device;
    serial_options.baud = static_cast<unsigned>(baud);
    channel.link = std::make_unique<tr::SerialLineSource>(
        io, serial_options,
        [this, feed, &channel](std::string_view line, std::int64_t received_ns) {
          std::lock_guard lock(mutex_);
          channel.last_line_ns = received_ns;
          ++channel.lines_since_sample;
          feed(line, received_ns);
        },
        status_handler(&channel));
  };

  switch (config.gnss.source) {
    case GnssSource::none:
      break;
    case GnssSource::gpsd: {
      gnss_->configured = true;
      gnss_->where = "gpsd at " + config.gnss.host + ":" + std::to_string(config.gnss.port);
      gnss_->gpsd =
          std::make_unique<sensors::GpsdJsonParser>(sensors::GpsdJsonSinks{on_fix, on_pps});
      tr::GpsdLineOptions gpsd_options;
      gpsd_options.host = config.gnss.host;
      gpsd_options.port = static_cast<std::uint16_t>(config.gnss.port);
      gnss_->link = std::make_unique<tr::GpsdLineSource>(
          io, gpsd_options,
          [this](std::string_view line, std::int64_t received_ns) {
            std::lock_guard lock(mutex_);
            gnss_->last_line_ns = received_ns;
            ++gnss_->lines_since_sample;
            gnss_->gpsd->feed_line(line, received_ns);
          },
          status_handler(gnss_.get()));
      break;
    }
    case GnssSource::nmea_serial:
    case GnssSource::sim: {
      const bool sim = config.gnss.source == GnssSource::sim;
      if (sim && !options_.sim_gnss_device)
        break;  // simulated rig without a stream
      gnss_->nmea = std::make_unique<sensors::NmeaReader>(sensors::NmeaReaderSinks{on_fix, {}});
      serial(*gnss_, sim ? options_.sim_gnss_device->string() : config.gnss.device,
             config.gnss.baud,
             [this](std::string_view line, std::int64_t t) { gnss_->nmea->feed_line(line, t); });
      break;
    }
  }
  switch (config.met.source) {
    case MetSource::none:
      break;
    case MetSource::nmea_serial:
      met_->nmea = std::make_unique<sensors::NmeaReader>(sensors::NmeaReaderSinks{{}, on_met});
      serial(*met_, config.met.device, config.met.baud > 0 ? config.met.baud : 4800,
             [this](std::string_view line, std::int64_t t) { met_->nmea->feed_line(line, t); });
      break;
    case MetSource::wxt_serial:
    case MetSource::sim: {
      const bool sim = config.met.source == MetSource::sim;
      if (sim && !options_.sim_met_device)
        break;
      met_->wxt = std::make_unique<sensors::WxtParser>(on_met);
      serial(*met_, sim ? options_.sim_met_device->string() : config.met.device,
             config.met.baud > 0 ? config.met.baud : 19200,
             [this](std::string_view line, std::int64_t t) { met_->wxt->feed_line(line, t); });
      break;
    }
  }
}

SensorHub::~SensorHub() {
  stop();
}

void SensorHub::start() {
  const std::int64_t now = tr::monotonic_now_ns();
  for (Channel* channel : {gnss_.get(), met_.get()}) {
    channel->started_ns = now;
    if (channel->link)
      channel->link->start();
  }
}

void SensorHub::stop() {
  for (Channel* channel : {gnss_.get(), met_.get()})
    if (channel && channel->link)
      channel->link->stop();
}

std::string SensorHub::state_locked(const Channel& channel, std::int64_t now_ns) const {
  if (!channel.configured)
    return "absent";
  switch (channel.link_status.state) {
    case tr::LinkState::stopped:
    case tr::LinkState::connecting:
      return "connecting";
    case tr::LinkState::disconnected:
      return "disconnected";
    case tr::LinkState::connected:
      break;
  }
  const bool lines_current =
      channel.last_line_ns && now_ns - *channel.last_line_ns <= channel.stale_ns;
  const bool garbled = lines_current && channel.lines_since_sample >= kGarbledLines;
  if (!channel.last_sample_ns)
    return garbled ? "garbled" : "waiting";
  const bool good_is_current =
      channel.last_good_ns && now_ns - *channel.last_good_ns <= channel.stale_ns;
  if (good_is_current)
    return "ok";
  const bool talking = now_ns - *channel.last_sample_ns <= channel.stale_ns;
  if (channel.sensor == HistorySensor::gnss && talking)
    return "no-fix";
  return garbled ? "garbled" : "stale";
}

std::string SensorHub::state(HistorySensor sensor, std::int64_t now_ns) const {
  std::lock_guard lock(mutex_);
  return state_locked(sensor == HistorySensor::gnss ? *gnss_ : *met_, now_ns);
}

std::vector<std::string> SensorHub::problems(std::int64_t now_ns) const {
  std::lock_guard lock(mutex_);
  std::vector<std::string> out;
  for (const Channel* channel : {gnss_.get(), met_.get()}) {
    const std::string state = state_locked(*channel, now_ns);
    if (state == "ok" || state == "absent")
      continue;
    std::string sentence =
        channel->label + " (" + channel->source_name + ", " + channel->where + "): ";
    if (state == "connecting")
      sentence += "connecting";
    else if (state == "disconnected")
      sentence += "disconnected: " + channel->link_status.reason;
    else if (state == "waiting")
      sentence += "no sample yet after " + seconds_text(now_ns - channel->started_ns);
    else if (state == "garbled") {
      const auto* counters = channel->counters();
      std::uint64_t rejected = 0;
      if (counters)
        for (const auto count : counters->rejected)
          rejected += count;
      sentence += "receiving but not understood: " + std::to_string(channel->lines_since_sample) +
                  " line(s) since the last sample, " + std::to_string(rejected) +
                  " rejected by the parser (a wrong baud rate or protocol?)";
    } else if (state == "no-fix")
      sentence += "no position fix for " +
                  seconds_text(now_ns - channel->last_good_ns.value_or(channel->started_ns));
    else
      sentence +=
          "stale: the newest sample is " + seconds_text(now_ns - *channel->last_sample_ns) + " old";
    out.push_back(std::move(sentence));
  }
  if (gnss_->time_jumps > 0 && gnss_->steady_since_jump < kSteadyFixes) {
    char jump[32];
    std::snprintf(jump, sizeof jump, "%+.1f", gnss_->last_jump_s);
    out.push_back(gnss_->label + " (" + gnss_->source_name + ", " + gnss_->where +
                  "): the receiver's clock jumped by " + jump +
                  " s against the rig's clock; its times are suspect until it runs steadily (" +
                  std::to_string(gnss_->steady_since_jump) + " of " + std::to_string(kSteadyFixes) +
                  " consistent fixes)");
  }
  return out;
}

SensorBatch SensorHub::take_batch(std::int64_t now_ns, bool evaluate_gaps) {
  std::lock_guard lock(mutex_);
  for (Channel* channel : {gnss_.get(), met_.get()}) {
    if (!channel->configured || !evaluate_gaps)
      continue;
    const std::string state = state_locked(*channel, now_ns);
    if (state != "ok" && !channel->gap_open) {
      // The history stops at the newest usable sample (or at startup, before the first).
      const std::int64_t start = channel->last_good_ns.value_or(channel->started_ns);
      pending_.gaps.push_back({channel->sensor, true, start, state});
      channel->gap_open = true;
      channel->gap_seen_ns = now_ns;
      channel->first_good_in_gap_ns.reset();
    } else if (state == "ok" && channel->gap_open) {
      pending_.gaps.push_back(
          {channel->sensor, false, channel->first_good_in_gap_ns.value_or(now_ns), "resumed"});
      channel->gap_open = false;
    }
  }
  SensorBatch batch = std::move(pending_);
  pending_ = {};
  return batch;
}

nlohmann::json SensorHub::status(std::int64_t now_ns) const {
  std::lock_guard lock(mutex_);
  nlohmann::json out;
  for (const Channel* channel : {gnss_.get(), met_.get()}) {
    nlohmann::json entry{{"source", channel->source_name},
                         {"state", state_locked(*channel, now_ns)},
                         {"device", channel->where}};
    entry["last_sample_age_s"] =
        channel->last_sample_ns
            ? nlohmann::json(static_cast<double>(now_ns - *channel->last_sample_ns) / 1e9)
            : nlohmann::json(nullptr);
    if (channel->link)
      entry["link"] = tr::to_json(channel->link->stats());
    if (const auto* counters = channel->counters())
      entry["parser"] = counters_json(*counters);
    entry["lines_since_sample"] = channel->lines_since_sample;
    if (channel->sensor == HistorySensor::gnss)
      entry["time_jumps"] = {
          {"count", channel->time_jumps},
          {"last_jump_s", channel->time_jumps > 0 ? nlohmann::json(channel->last_jump_s)
                                                  : nlohmann::json(nullptr)},
          {"steady_fixes_since", channel->steady_since_jump}};
    out[channel->sensor == HistorySensor::gnss ? "gnss" : "met"] = std::move(entry);
  }
  if (latest_fix_) {
    out["gnss"]["latest"] = {
        {"latitude_deg", optional_json(latest_fix_->latitude_deg)},
        {"longitude_deg", optional_json(latest_fix_->longitude_deg)},
        {"ellipsoidal_height_m", optional_json(latest_fix_->ellipsoidal_height_m)},
        {"satellites_used", latest_fix_->satellites_used
                                ? nlohmann::json(*latest_fix_->satellites_used)
                                : nlohmann::json(nullptr)},
        {"hdop", optional_json(latest_fix_->hdop)}};
    const double lat = *latest_fix_->latitude_deg;
    const double lon = *latest_fix_->longitude_deg;
    const geodesy::UtmPosition utm = geodesy::utm_of(lat, lon);
    out["gnss"]["latest"]["utm"] = {
        {"zone", utm.designator}, {"easting_m", utm.easting_m}, {"northing_m", utm.northing_m}};
    out["gnss"]["latest"]["mgrs"] = geodesy::mgrs_of(lat, lon);
    // Each named target from the rig's fix: geodesic range and azimuth (WGS84), and its
    // height above or below the rig in the rig's east-north-up frame.
    nlohmann::json targets = nlohmann::json::array();
    const geodesy::LocalFrame frame({lat, lon, latest_fix_->ellipsoidal_height_m.value_or(0.0)});
    for (const auto& target : targets_) {
      const geodesy::GeodesicRange range =
          geodesy::geodesic_inverse(lat, lon, target.latitude_deg, target.longitude_deg);
      const geodesy::EnuPoint enu =
          frame.to_enu({target.latitude_deg, target.longitude_deg, target.height_m});
      targets.push_back({{"name", target.name},
                         {"range_m", range.distance_m},
                         {"azimuth_deg", range.forward_azimuth_deg},
                         {"east_m", enu.east_m},
                         {"north_m", enu.north_m},
                         {"up_m", enu.up_m}});
    }
    out["targets"] = std::move(targets);
  }
  return out;
}

std::optional<sensors::GnssFix> SensorHub::latest_fix() const {
  std::lock_guard lock(mutex_);
  return latest_fix_;
}
std::optional<sensors::GnssFix> SensorHub::latest_timed_fix() const {
  std::lock_guard lock(mutex_);
  return latest_timed_fix_;
}
std::optional<sensors::PpsSample> SensorHub::latest_time_offset() const {
  std::lock_guard lock(mutex_);
  return latest_offset_;
}

}  // namespace rv::firmware
