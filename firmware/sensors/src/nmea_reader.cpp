#include "rv/firmware/sensors/nmea_reader.hpp"

#include "rv/core/parse.hpp"

namespace rv::firmware::sensors {

NmeaReader::NmeaReader(NmeaReaderSinks sinks, NmeaFramingOptions options)
    : sinks_(std::move(sinks)), options_(options), gnss_(sinks_.on_fix) {}

LineOutcome NmeaReader::reject(Rejection rejection) {
  counters_.count_reject(rejection.reason);
  last_rejection_ = std::move(rejection);
  return LineOutcome::rejected;
}

LineOutcome NmeaReader::feed_line(std::string_view line, std::int64_t monotonic_ns) {
  ++counters_.lines;
  if (line.size() <= options_.max_line_bytes && rv::trim(line).empty()) {
    ++counters_.blank_lines;
    return LineOutcome::blank;
  }
  NmeaFramingResult framed = parse_nmea_sentence(line, options_);
  if (auto* rejection = std::get_if<Rejection>(&framed)) {
    return reject(std::move(*rejection));
  }
  const NmeaSentence& sentence = std::get<NmeaSentence>(framed);
  if (!sentence.proprietary && is_nmea_gnss_type(sentence.type)) {
    DecodeResult result = gnss_.consume(sentence, monotonic_ns);
    if (result.rejection)
      return reject(std::move(*result.rejection));
    counters_.invalid_values += result.invalid_values;
    ++counters_.decoded;
    return LineOutcome::decoded;
  }
  if (!sentence.proprietary && is_nmea_weather_type(sentence.type)) {
    NmeaWeatherResult result = decode_nmea_weather(sentence, monotonic_ns);
    if (result.decode.rejection)
      return reject(std::move(*result.decode.rejection));
    counters_.invalid_values += result.decode.invalid_values;
    ignored_transducers_ += result.ignored_transducers;
    ++counters_.decoded;
    if (result.sample && sinks_.on_met)
      sinks_.on_met(*result.sample);
    return LineOutcome::decoded;
  }
  counters_.count_ignored(sentence.type);
  return LineOutcome::ignored;
}

}  // namespace rv::firmware::sensors
