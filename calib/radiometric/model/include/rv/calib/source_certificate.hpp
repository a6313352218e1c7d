#pragma once
// The source certificate of an integrating (Hoffman) sphere: its spectral radiance at the
// exit port, one column per source setting (lamp level), as the calibration lab gives it.
// Format (docs/formats/radiometric-calibration.md, "Source certificate"): a spectral table
// CSV "wavelength_nm,<setting>,<setting>…" in W m⁻² sr⁻¹ nm⁻¹, '#' comments allowed.
//
// Band radiance (DESIGN.md, "Physics conventions"):
//   L_c = ∫ L(λ) r_c(λ) dλ / ∫ r_c(λ) dλ
// with r_c the channel's relative spectral response (per unit energy).
#include <filesystem>
#include <string>
#include <vector>

#include "rv/spectral/spectrum.hpp"

namespace rv::calib {

struct SourceCertificate {
  std::filesystem::path file{};
  std::vector<spectral::Spectrum> settings{};  // one spectral radiance per setting, named
};

// Reads and checks a certificate. rv::Error naming the file and line for a missing or
// non-finite value, a negative radiance, a wavelength that does not increase, or a gap in
// the wavelength grid (a step more than 4 × the table's median step: the lab's table is
// uniformly sampled, so a larger step means rows are missing).
SourceCertificate read_source_certificate(const std::filesystem::path& path);

// Index of the setting called `name`; rv::Error naming the certificate and its settings.
std::size_t setting_index(const SourceCertificate& certificate, const std::string& name);

// L_c above over the response's range. rv::Error when the radiance does not cover the
// response's support (more than 0.1 % of ∫r outside the certificate's range), when ∫r ≤ 0,
// or when the result is not finite. `what` names the pair in messages.
double band_radiance(const spectral::Spectrum& radiance, const spectral::Spectrum& response,
                     const std::string& what);

// The channel responses r, g, b: a catalogue name ("nikon-d70") or a spectral table CSV with
// three value columns in the order r, g, b. rv::Error otherwise.
std::vector<spectral::Spectrum> load_camera_response(const std::string& name_or_file);

}  // namespace rv::calib
