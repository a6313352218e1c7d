#include "rv/firmware/make_rig_gpio.hpp"

#include "rv/firmware/libgpiod_rig_gpio.hpp"

namespace rv::firmware {

std::unique_ptr<RigGpio> make_rig_gpio(const RigConfig& config, const GpioRequestOptions& options,
                                       std::shared_ptr<SimulatedClock> clock,
                                       const SimulatedGpioOptions& sim_options) {
  switch (config.gpio.driver) {
    case GpioDriver::gpiod:
      return std::make_unique<LibgpiodRigGpio>(config, options);
    case GpioDriver::sim: {
      SimulatedGpioOptions sim = sim_options;
      if (sim.cameras.empty())
        sim.cameras = simulated_camera_timings(config, sim.default_jitter_ms);
      return std::make_unique<SimulatedRigGpio>(plan_gpio_lines(config, options), std::move(sim),
                                                std::move(clock));
    }
  }
  return nullptr;
}

}  // namespace rv::firmware
