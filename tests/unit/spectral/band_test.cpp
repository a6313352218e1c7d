#include <doctest/doctest.h>

#include <cmath>

#include "rv/core/error.hpp"
#include "rv/spectral/band.hpp"
#include "rv/spectral/band_average.hpp"
#include "rv/spectral/spectral_library.hpp"

using namespace rv::spectral;

TEST_CASE("camera RGB bands load from the built-in sensitivities") {
  const BandSet d70 = load_band_set("nikon-d70");
  CHECK(d70.kind == BandSetKind::camera_rgb);
  REQUIRE(d70.bands.size() == 3);
  CHECK(d70.bands[0].name == "r");
  // Red, green and blue centres in their familiar order and places.
  CHECK(d70.band("r").centre_nm() > 580);
  CHECK(d70.band("g").centre_nm() == doctest::Approx(530).epsilon(0.05));
  CHECK(d70.band("b").centre_nm() < 480);
  CHECK_THROWS_WITH_AS(d70.band("ir"), doctest::Contains("one of r, g, b"), rv::Error);
}

TEST_CASE("hyperspectral triangles are a partition of unity between the end centres") {
  const BandSet hs = load_band_set("hyperspectral:400:700:10");
  REQUIRE(hs.bands.size() == 31);
  CHECK(hs.bands.front().name == "b400");
  CHECK(hs.bands.back().name == "b700");
  CHECK(hs.band("b550").centre_nm() == doctest::Approx(550).epsilon(1e-14));
  for (const double wavelength : {400.0, 433.3, 555.5, 699.0}) {
    double sum = 0.0;
    for (const auto& band : hs.bands) {
      if (band.response.covers(wavelength))
        sum += band.response.value_at(wavelength);
    }
    CAPTURE(wavelength);
    CHECK(sum == doctest::Approx(1.0).epsilon(1e-12));
  }
  // The end bands are half triangles: the set covers exactly 400–700 nm, so a table measured
  // over that range serves every band (issue 22, also found: it was refused).
  CHECK(hs.bands.front().response.wavelengths_nm().front() == doctest::Approx(400.0));
  CHECK(hs.bands.back().response.wavelengths_nm().back() == doctest::Approx(700.0));
  CHECK(hs.band("b400").centre_nm() == doctest::Approx(400.0 + 10.0 / 3.0).epsilon(1e-12));
  const Spectrum measured("measured", {400.0, 700.0}, {0.2, 0.8});
  for (const auto& band : hs.bands) {
    CAPTURE(band.name);
    CHECK(std::isfinite(band_average(measured, band).value));
  }
  CHECK(band_average(measured, hs.band("b550")).value == doctest::Approx(0.5).epsilon(1e-12));
  CHECK_THROWS_AS(load_band_set("hyperspectral:400:700"), rv::Error);
  CHECK_THROWS_AS(load_band_set("hyperspectral:700:400:10"), rv::Error);
}

TEST_CASE("the LWIR band is centred at 11 µm") {
  const BandSet lwir = load_band_set("lwir");
  CHECK(lwir.kind == BandSetKind::lwir);
  CHECK(lwir.bands.at(0).centre_nm() == doctest::Approx(11000).epsilon(1e-12));
}

TEST_CASE("bad band references and responses are refused") {
  CHECK_THROWS_WITH_AS(load_band_set("nikon-d1x"), doctest::Contains("unknown spectrum"),
                       rv::Error);
  CHECK_THROWS_WITH_AS(make_band("neg", Spectrum("neg", {400, 500}, {1.0, -0.1})),
                       doctest::Contains("negative response"), rv::Error);
  CHECK_THROWS_WITH_AS(make_band("zero", Spectrum("zero", {400, 500}, {0.0, 0.0})),
                       doctest::Contains("zero everywhere"), rv::Error);
}

TEST_CASE("spectrum references pick tables and columns") {
  CHECK(load_spectra("colorchecker-babelcolor").size() == 24);
  CHECK(load_spectrum("colorchecker-ohta/dark_skin").name() == "dark_skin");
  CHECK(load_spectrum("d65").size() == 97);
  CHECK_THROWS_WITH_AS(load_spectrum("nikon-d70"), doctest::Contains("several spectra"), rv::Error);
  CHECK_THROWS_WITH_AS(load_spectrum("nikon-d70/ir"), doctest::Contains("one of r, g, b"),
                       rv::Error);
}
