#include "rv/skyfill/blind_spot.hpp"

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "rv/core/angles.hpp"
#include "rv/core/error.hpp"
#include "rv/sphere/sphere_map.hpp"

namespace rv::skyfill {
namespace {

constexpr std::size_t kQuadraticTerms = 6;
constexpr std::size_t kMinRingPerTerm = 3;

using sphere::Direction;

double dot3(const Direction& a, const Direction& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

std::string plane_name(const image::RadianceImage& map, std::size_t b) {
  return std::string(sphere::kUncertaintyPrefix) + map.bands()[b].name;
}

void mark_filled(image::RadianceImage& map, std::size_t pixel) {
  sphere::set_pixel(map, pixel, sphere::Provenance::filled);
  map.saturated_mask()[pixel] = 0;
}

// Harmonic inpainting: Σ_j w_ij (f_i − f_j) = 0 for every unknown pixel i, with finite-volume
// weights w = (edge length) / (centre distance) on the sphere: between columns of row y,
// Δe / (cos e_y Δa); across the edge between rows at elevation e_edge, cos e_edge Δa / Δe.
BlindSpotFill fill_harmonic(image::RadianceImage& map, const sphere::LatLongGrid& grid,
                            const std::vector<std::size_t>& region,
                            const std::vector<std::uint8_t>& known, BlindSpotFill result) {
  result.method = "harmonic";
  const std::size_t w = grid.width(), h = grid.height();
  const bool sky = result.sky;
  std::vector<int> unknown(grid.pixel_count(), -1);
  for (std::size_t i = 0; i < region.size(); ++i)
    unknown[region[i]] = static_cast<int>(i);
  const double da = 2.0 * std::numbers::pi / static_cast<double>(w);
  const double de = std::numbers::pi / static_cast<double>(h);
  const std::size_t bands = map.band_count();
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(region.size()),
                                              static_cast<Eigen::Index>(bands));
  std::vector<double> boundary_sum(bands, 0), boundary_sq(bands, 0), boundary_sigma(bands, 0);
  std::size_t boundary = 0;
  for (std::size_t i = 0; i < region.size(); ++i) {
    const std::size_t p = region[i], x = p % w, y = p / w;
    const auto r = static_cast<Eigen::Index>(i);
    double diagonal = 0;
    const auto couple = [&](std::size_t q, double weight) {
      if (is_sky_row(grid, q / w) != sky)
        return;  // the horizon is a wall
      if (unknown[q] >= 0) {
        diagonal += weight;
        triplets.emplace_back(r, unknown[q], -weight);
      } else if (known[q]) {
        diagonal += weight;
        ++boundary;
        for (std::size_t b = 0; b < bands; ++b) {
          const double v = static_cast<double>(map.plane(b)[q]);
          rhs(r, static_cast<Eigen::Index>(b)) += weight * v;
          boundary_sum[b] += v;
          boundary_sq[b] += v * v;
          boundary_sigma[b] += static_cast<double>(map.extra_plane(plane_name(map, b))[q]);
        }
      }
    };
    const double horizontal = de / (std::cos(grid.elevation_rad(y)) * da);
    couple(y * w + (x + 1) % w, horizontal);
    couple(y * w + (x + w - 1) % w, horizontal);
    if (y > 0)
      couple((y - 1) * w + x, std::cos(grid.elevation_top_rad(y)) * da / de);
    if (y + 1 < h)
      couple((y + 1) * w + x, std::cos(grid.elevation_bottom_rad(y)) * da / de);
    triplets.emplace_back(r, r, diagonal);
  }
  result.ring_pixels = boundary;
  if (boundary == 0) {
    result.note = "no measured pixel borders the region on its side of the horizon";
    return result;
  }
  Eigen::SparseMatrix<double> a(static_cast<Eigen::Index>(region.size()),
                                static_cast<Eigen::Index>(region.size()));
  a.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(a);
  if (solver.info() != Eigen::Success) {
    result.note = "the Laplace system could not be factorised";
    return result;
  }
  const Eigen::MatrixXd f = solver.solve(rhs);
  if (solver.info() != Eigen::Success || !f.allFinite()) {
    result.note = "the Laplace solution is not finite";
    return result;
  }
  const auto n = static_cast<double>(boundary);
  for (std::size_t b = 0; b < bands; ++b) {
    const double mean = boundary_sum[b] / n;
    const double scatter = std::sqrt(std::max(boundary_sq[b] / n - mean * mean, 0.0));
    result.ring_rms.push_back(scatter);
    const double sigma = std::hypot(scatter, boundary_sigma[b] / n);
    auto& plane = map.plane(b);
    auto& u = map.extra_plane(plane_name(map, b));
    for (std::size_t i = 0; i < region.size(); ++i) {
      plane[region[i]] = static_cast<float>(
          std::max(f(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(b)), 0.0));
      u[region[i]] = static_cast<float>(sigma);
    }
  }
  for (const std::size_t p : region)
    mark_filled(map, p);
  result.filled = true;
  return result;
}

}  // namespace

bool is_sky_row(const sphere::LatLongGrid& grid, std::size_t y) {
  return grid.elevation_rad(y) > 0.0;
}

std::vector<std::vector<std::size_t>> connected_regions(const sphere::LatLongGrid& grid,
                                                        const std::vector<std::uint8_t>& mask) {
  const std::size_t w = grid.width(), h = grid.height();
  if (mask.size() != grid.pixel_count())
    throw Error({.field = "mask", .expected = "one byte per pixel"}, "bad mask");
  std::vector<std::uint8_t> seen(mask.size(), 0);
  std::vector<std::vector<std::size_t>> regions;
  std::vector<std::size_t> stack;
  for (std::size_t start = 0; start < mask.size(); ++start) {
    if (!mask[start] || seen[start])
      continue;
    const bool sky = is_sky_row(grid, start / w);
    std::vector<std::size_t> region;
    stack.push_back(start);
    seen[start] = 1;
    while (!stack.empty()) {
      const std::size_t p = stack.back();
      stack.pop_back();
      region.push_back(p);
      const std::size_t x = p % w, y = p / w;
      const auto visit = [&](std::size_t q) {
        if (mask[q] && !seen[q] && is_sky_row(grid, q / w) == sky) {
          seen[q] = 1;
          stack.push_back(q);
        }
      };
      visit(y * w + (x + 1) % w);
      visit(y * w + (x + w - 1) % w);
      if (y > 0)
        visit((y - 1) * w + x);
      if (y + 1 < h)
        visit((y + 1) * w + x);
    }
    std::sort(region.begin(), region.end());
    regions.push_back(std::move(region));
  }
  return regions;
}

BlindSpotFill fill_blind_spot(image::RadianceImage& map, const sphere::LatLongGrid& grid,
                              const std::vector<std::size_t>& region,
                              const std::vector<std::uint8_t>& known,
                              const BlindSpotOptions& options) {
  BlindSpotFill result;
  if (region.empty())
    return result;
  const std::size_t w = grid.width();
  result.pixels = region.size();
  result.sky = is_sky_row(grid, region.front() / w);
  Direction centre{0, 0, 0};
  for (const std::size_t p : region) {
    const double omega = grid.solid_angle_sr(p / w);
    result.solid_angle_sr += omega;
    const Direction d = grid.direction(p % w, p / w);
    for (int k = 0; k < 3; ++k)
      centre[static_cast<std::size_t>(k)] += omega * d[static_cast<std::size_t>(k)];
  }
  const double length = std::sqrt(dot3(centre, centre));
  const double pixel_rad = std::numbers::pi / static_cast<double>(grid.height());
  if (length > 1e-9 * result.solid_angle_sr) {
    for (auto& c : centre)
      c /= length;
    double radius = 0;
    for (const std::size_t p : region)
      radius = std::max(
          radius, std::acos(std::clamp(dot3(centre, grid.direction(p % w, p / w)), -1.0, 1.0)));
    radius += 0.5 * pixel_rad;
    result.radius_deg = radius / kRadiansPerDegree;
    result.centre_elevation_deg = std::asin(std::clamp(centre[2], -1.0, 1.0)) / kRadiansPerDegree;
    result.centre_azimuth_deg =
        std::fmod(std::atan2(centre[0], centre[1]) / kRadiansPerDegree + 360.0, 360.0);
  } else {
    result.radius_deg = 180.0;
  }
  if (!result.sky)
    return fill_harmonic(map, grid, region, known, result);
  if (result.radius_deg > options.max_fit_radius_deg) {
    result.note = "hole wider than the angular fit's limit";
    return fill_harmonic(map, grid, region, known, result);
  }

  // Ring of measured sky pixels around the hole.
  const double radius = result.radius_deg * kRadiansPerDegree;
  const double outer =
      radius + std::max(options.ring_width_deg * kRadiansPerDegree, 3.0 * pixel_rad);
  // Tangent basis at the centre.
  const Direction helper = std::abs(centre[2]) < 0.9 ? Direction{0, 0, 1} : Direction{1, 0, 0};
  Direction e1{helper[1] * centre[2] - helper[2] * centre[1],
               helper[2] * centre[0] - helper[0] * centre[2],
               helper[0] * centre[1] - helper[1] * centre[0]};
  const double n1 = std::sqrt(dot3(e1, e1));
  for (auto& c : e1)
    c /= n1;
  const Direction e2{centre[1] * e1[2] - centre[2] * e1[1], centre[2] * e1[0] - centre[0] * e1[2],
                     centre[0] * e1[1] - centre[1] * e1[0]};
  const auto basis = [&](const Direction& d, double* row) {
    const double theta = std::acos(std::clamp(dot3(centre, d), -1.0, 1.0));
    const double phi = std::atan2(dot3(d, e2), dot3(d, e1));
    const double u = theta * std::cos(phi) / outer, v = theta * std::sin(phi) / outer;
    row[0] = 1, row[1] = u, row[2] = v, row[3] = u * u, row[4] = u * v, row[5] = v * v;
  };
  std::vector<std::size_t> ring;
  for (std::size_t p = 0; p < grid.pixel_count(); ++p) {
    if (!known[p] || !is_sky_row(grid, p / w))
      continue;
    const double angle =
        std::acos(std::clamp(dot3(centre, grid.direction(p % w, p / w)), -1.0, 1.0));
    if (angle > radius && angle <= outer)
      ring.push_back(p);
  }
  result.ring_pixels = ring.size();
  if (ring.size() < kMinRingPerTerm * kQuadraticTerms) {
    result.note = "too few measured pixels in the ring for the angular fit";
    return fill_harmonic(map, grid, region, known, result);
  }
  const auto rows = static_cast<Eigen::Index>(ring.size());
  const auto bands = static_cast<Eigen::Index>(map.band_count());
  Eigen::MatrixXd a(rows, static_cast<Eigen::Index>(kQuadraticTerms));
  Eigen::MatrixXd y(rows, bands);
  Eigen::VectorXd weight(rows);
  for (Eigen::Index r = 0; r < rows; ++r) {
    const std::size_t p = ring[static_cast<std::size_t>(r)];
    double row[kQuadraticTerms];
    basis(grid.direction(p % w, p / w), row);
    weight(r) = std::sqrt(grid.solid_angle_sr(p / w));
    for (Eigen::Index c = 0; c < a.cols(); ++c)
      a(r, c) = weight(r) * row[c];
    for (Eigen::Index b = 0; b < bands; ++b)
      y(r, b) = weight(r) * static_cast<double>(map.plane(static_cast<std::size_t>(b))[p]);
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  if (qr.rank() < a.cols()) {
    result.note = "the ring does not constrain the quadratic (rank-deficient)";
    return fill_harmonic(map, grid, region, known, result);
  }
  const Eigen::MatrixXd coefficients = qr.solve(y);
  const Eigen::MatrixXd residual = a * coefficients - y;
  const double weight_sum = weight.squaredNorm();
  result.method = "angular quadratic";
  for (Eigen::Index b = 0; b < bands; ++b) {
    const double rms = std::sqrt(residual.col(b).squaredNorm() / weight_sum);
    result.ring_rms.push_back(rms);
    double ring_sigma = 0;
    const auto& ring_u = map.extra_plane(plane_name(map, static_cast<std::size_t>(b)));
    for (const std::size_t p : ring)
      ring_sigma += static_cast<double>(ring_u[p]);
    ring_sigma /= static_cast<double>(ring.size());
    const double sigma = std::hypot(rms, ring_sigma);
    auto& plane = map.plane(static_cast<std::size_t>(b));
    auto& u = map.extra_plane(plane_name(map, static_cast<std::size_t>(b)));
    for (const std::size_t p : region) {
      double row[kQuadraticTerms];
      basis(grid.direction(p % w, p / w), row);
      double value = 0;
      for (Eigen::Index c = 0; c < a.cols(); ++c)
        value += row[c] * coefficients(c, b);
      if (!std::isfinite(value))
        throw Error("blind-spot fit produced a non-finite value");
      plane[p] = static_cast<float>(std::max(value, 0.0));
      u[p] = static_cast<float>(sigma);
    }
  }
  for (const std::size_t p : region)
    mark_filled(map, p);
  result.filled = true;
  return result;
}

}  // namespace rv::skyfill
