#pragma once
// Geometry and meteorology that drive the clear-sky spectrum: relative optical air mass, the
// Earth–Sun distance factor and precipitable water from surface temperature and humidity.
namespace rv::atmosphere {

// Relative optical air mass at apparent (refracted) zenith angle z, Kasten & Young (1989),
// Appl. Opt. 28:4735, eq. 3: m = 1 / (cos z + 0.50572 (96.07995° − z)^−1.6364).
// rv::Error (field "apparent_zenith_deg") unless 0 ≤ z < 90°: at and below the horizon the
// direct beam is gone and no air mass is defined for it.
double kasten_young_1989_air_mass(double apparent_zenith_deg);

// (r0 / r)², the extraterrestrial irradiance factor for day of year N (1 … 366), Spencer
// (1971), Search 2(5):172, as used by Bird & Riordan (1986) eqs. 2-2 and 2-3, with the day
// angle Γ = 2π (N − 1) / 365.
double earth_sun_distance_factor(int day_of_year);

// Precipitable water (cm) from air temperature (°C) and relative humidity (%), Gueymard
// (1994), Solar Energy 53:57-71: w = 0.1 H_v ρ_v with the apparent water-vapour scale height
// H_v = 0.4976 + 1.5265 θ + exp(13.6897 θ − 14.9188 θ³) km (θ = T / 273.15, eq. 4), the
// vapour density ρ_v = 216.7 RH e_s / (100 T) g m⁻³ (eq. 2) and the saturation pressure
// e_s = exp(22.330 − 49.140 (100/T) − 10.922 (100/T)² − 0.39015 T/100) hPa (Gueymard 1993,
// J. Appl. Meteor. 32:1294, eq. 1); T in K. Like pvlib's gueymard94_pw the result is floored
// at 0.1 cm (the formula's lower limit of validity). rv::Error unless −60 ≤ t ≤ 60 °C and
// 0 ≤ RH ≤ 100 %.
double precipitable_water_gueymard94_cm(double temperature_c, double relative_humidity_pct);

}  // namespace rv::atmosphere
