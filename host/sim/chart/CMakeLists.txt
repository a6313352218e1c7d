# rv_sim_chart: a ColorChecker photographed by the virtual rig's sensor (issue 7). The chart is
# a Lambertian board lit by a spectral irradiance (the at-range scene's face irradiance or any
# SPD), imaged through a homography onto a Bayer sensor (spectral QE in photons, shot and read
# noise, PRNU, ADC) and converted to calibrated band radiance with the responsivity a Hoffman
# sphere calibration (CIE A source) would give. It shares no formula with rv_calib_color's
# prediction (DESIGN.md, "Honest validation").
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
add_library(rv_sim_chart STATIC src/chart_capture.cpp src/at_range_chart.cpp)
target_include_directories(rv_sim_chart PUBLIC include)
target_link_libraries(rv_sim_chart PUBLIC rv_core rv_spectral rv_image rv_sim_sensor rv_sim_world
                      nlohmann_json::nlohmann_json PRIVATE opencv_core opencv_imgproc)
rv_set_warnings(rv_sim_chart)
