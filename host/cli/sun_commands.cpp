// rview sun: the solar position (NREL SPA, Reda & Andreas 2004) for a place and an instant.
//   rview sun --lat DEG --lon DEG --elevation M --time ISO8601 [--pressure HPA]
//             [--temperature C] [--delta-t S] [--slope DEG [--surface-azimuth DEG]]
#include <spdlog/fmt/fmt.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "cli_support.hpp"
#include "rv/core/parse.hpp"
#include "rv/sun/iso8601.hpp"
#include "rv/sun/solar_position.hpp"

namespace rv::cli {
namespace {

struct SunArgs {
  std::string latitude;
  std::string longitude;
  std::string elevation;
  std::string time;
  std::string pressure = "1013.25";
  std::string temperature = "15";
  std::string delta_t = "69.2";
  std::string slope;
  std::string surface_azimuth;
};

double number(const std::string& text, const char* option) {
  return parse_finite_double(text, ErrorContext{.field = option});
}

// Solar-position fields name the library's input; on the command line name the option.
const char* option_for_field(const std::string& field) {
  if (field == "latitude_deg")
    return "--lat";
  if (field == "longitude_deg")
    return "--lon";
  if (field == "elevation_m")
    return "--elevation";
  if (field == "pressure_hpa")
    return "--pressure";
  if (field == "temperature_c")
    return "--temperature";
  if (field == "delta_t_s")
    return "--delta-t";
  if (field == "surface_slope_deg")
    return "--slope";
  if (field == "surface_azimuth_rotation_deg")
    return "--surface-azimuth";
  return "--time";  // year, month, day, hour, minute, second, timezone_h
}

// The SPA's rise/transit/set (paper A.2) are the events of the UT day that starts at 0h UT
// of the input's calendar date; west or east of Greenwich an event can fall on the previous
// or next local date, which is the date written here.
std::string event_time(const sun::CivilTime& date, double local_hours) {
  const double ut_fraction = std::fmod(local_hours / 24.0 - date.timezone_h / 24.0 + 2.0, 1.0);
  const int day_offset = static_cast<int>(std::floor(ut_fraction + date.timezone_h / 24.0));
  return sun::format_iso8601_local(sun::add_days(date, day_offset), local_hours);
}

// The sunrise, transit and sunset of the input's local calendar date. The paper's events
// belong to a UT day (above), so west of Greenwich its sunset is the previous evening's and
// east of it the sunrise can be the next morning's; the events of the UT days before and
// after are computed too, and each event is the one that falls on the local date.
struct LocalDayEvents {
  std::optional<std::string> sunrise, transit, sunset;
};

LocalDayEvents local_day_events(const sun::CivilTime& time, const sun::SolarPositionInput& base) {
  LocalDayEvents events;
  const std::string local_date = sun::format_iso8601_local(time, 12.0).substr(0, 10);
  const auto take = [&](std::optional<std::string>& slot, const sun::CivilTime& date,
                        const std::optional<double>& hours) {
    if (slot || !hours)
      return;
    const std::string text = event_time(date, *hours);
    if (text.substr(0, 10) == local_date)
      slot = text;
  };
  for (const int offset : {0, -1, 1}) {
    const sun::CivilTime date = sun::add_days(time, offset);
    sun::SolarPositionInput input = base;
    input.year = date.year;
    input.month = date.month;
    input.day = date.day;
    sun::SolarPosition p;
    try {
      p = sun::solar_position(input);
    } catch (const Error&) {
      if (offset == 0)
        throw;
      continue;  // a neighbouring day outside the algorithm's years (−2000 … 6000)
    }
    take(events.sunrise, date, p.sunrise_h);
    take(events.transit, date, p.transit_h);
    take(events.sunset, date, p.sunset_h);
  }
  return events;
}

nlohmann::json or_null(const std::optional<std::string>& text) {
  return text ? nlohmann::json(*text) : nlohmann::json(nullptr);
}

void run_sun(const GlobalOptions& options, const SunArgs& args, bool has_slope) {
  const sun::CivilTime time = sun::parse_iso8601(args.time, ErrorContext{.field = "--time"});
  sun::SolarPositionInput input = sun::solar_position_input(time, number(args.latitude, "--lat"),
                                                            number(args.longitude, "--lon"),
                                                            number(args.elevation, "--elevation"));
  input.pressure_hpa = number(args.pressure, "--pressure");
  input.temperature_c = number(args.temperature, "--temperature");
  input.delta_t_s = number(args.delta_t, "--delta-t");
  if (has_slope) {
    input.surface_slope_deg = number(args.slope, "--slope");
    if (!args.surface_azimuth.empty())
      input.surface_azimuth_rotation_deg = number(args.surface_azimuth, "--surface-azimuth");
  }

  sun::SolarPosition position;
  try {
    position = sun::solar_position(input);
  } catch (const Error& error) {
    ErrorContext context = error.context();
    const std::string field = context.field;
    context.field = option_for_field(field);
    if (context.field == std::string("--time"))
      context.got = "'" + args.time + "' (" + field + ")";
    throw Error(std::move(context), error.description());
  }
  const Vec3 direction = sun::sun_direction_enu(position);
  const LocalDayEvents day = local_day_events(time, input);

  nlohmann::json result = {
      {"time", args.time},
      {"julian_day", position.julian_day},
      {"zenith_deg", position.zenith_deg},
      {"azimuth_deg", position.azimuth_deg},
      {"elevation_deg", position.elevation_deg},
      {"declination_deg", position.declination_deg},
      {"hour_angle_deg", position.hour_angle_deg},
      {"equation_of_time_min", position.equation_of_time_min},
      {"refraction_applied", position.refraction_applied},
      {"sunrise", or_null(day.sunrise)},
      {"transit", or_null(day.transit)},
      {"sunset", or_null(day.sunset)},
      {"earth_sun_distance_au", position.earth_sun_distance_au},
      {"sun_angular_radius_deg", position.sun_angular_radius_deg},
      {"direction_enu", {direction.x, direction.y, direction.z}},
      {"delta_t_s", input.delta_t_s},
  };
  if (has_slope)
    result["incidence_deg"] = position.incidence_deg;

  print_result(options, result, [&] {
    const auto clock = [](const std::optional<std::string>& text) -> std::string {
      return text ? text->substr(11, 8) : std::string("none");
    };
    fmt::print(
        "sun at {} ({:.6f}, {:.6f}, {} m): zenith {:.5f} deg, azimuth {:.5f} deg, "
        "elevation {:.5f} deg\n",
        args.time, input.latitude_deg, input.longitude_deg, input.elevation_m, position.zenith_deg,
        position.azimuth_deg, position.elevation_deg);
    if (has_slope)
      fmt::print("incidence on the surface {:.5f} deg\n", position.incidence_deg);
    const long offset_min = std::lround(std::abs(time.timezone_h) * 60.0);
    fmt::print("sunrise {}, transit {}, sunset {} (local time, UTC{}{:02d}:{:02d}, on {})\n",
               clock(day.sunrise), clock(day.transit), clock(day.sunset),
               time.timezone_h < 0 ? '-' : '+', offset_min / 60, offset_min % 60,
               sun::format_iso8601_local(time, 12.0).substr(0, 10));
    fmt::print("Earth-Sun distance {:.6f} AU, sun angular radius {:.5f} deg\n",
               position.earth_sun_distance_au, position.sun_angular_radius_deg);
  });
}

}  // namespace

void add_sun_commands(CLI::App& app, const GlobalOptions& options) {
  auto args = std::make_shared<SunArgs>();
  CLI::App* sun = app.add_subcommand(
      "sun", "Solar position (NREL SPA): zenith, azimuth, incidence, sunrise/transit/sunset");
  sun->add_option("--lat", args->latitude, "Latitude, degrees north (-90 ... 90)")->required();
  sun->add_option("--lon", args->longitude, "Longitude, degrees east (-180 ... 180)")->required();
  sun->add_option("--elevation", args->elevation, "Elevation above sea level, m")->required();
  sun->add_option("--time", args->time,
                  "Instant with UTC offset, e.g. 2003-10-17T12:30:30-07:00 or ...Z")
      ->required();
  sun->add_option("--pressure", args->pressure, "Annual mean local pressure, hPa (refraction)")
      ->capture_default_str();
  sun->add_option("--temperature", args->temperature,
                  "Annual mean local temperature, deg C (refraction)")
      ->capture_default_str();
  sun->add_option("--delta-t", args->delta_t, "Delta T = TT - UT1, seconds")->capture_default_str();
  CLI::Option* slope =
      sun->add_option("--slope", args->slope, "Surface tilt from horizontal, degrees");
  sun->add_option("--surface-azimuth", args->surface_azimuth,
                  "Surface azimuth rotation from south, positive west, degrees")
      ->needs(slope);
  sun->callback([&options, args, slope] { run_sun(options, *args, slope->count() > 0); });
}

}  // namespace rv::cli
