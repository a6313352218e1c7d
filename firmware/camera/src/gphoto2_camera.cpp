// Opening a camera on a port and downloading what a capture produced (see gphoto2_camera.hpp).
#include "rv/firmware/gphoto2_camera.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <mutex>
#include <string_view>
#include <thread>

#include "gphoto2_camera_impl.hpp"
#include "rv/core/error.hpp"

namespace rv::firmware {

namespace {

using gphoto2::Context;

std::int64_t ms_to_ns(double ms) {
  return static_cast<std::int64_t>(ms * 1e6);
}

// The whole camera filesystem, folder by folder from "/", files in listing order. Resets
// the filesystem cache first: camlibs (Directory Browse among them) cache folder listings.
std::vector<std::pair<std::string, std::string>> list_all_files(GphotoCamera::Impl& impl) {
  Context& context = impl.context;
  context.check(gp_filesystem_reset(impl.camera->fs), "reset the filesystem cache");
  std::vector<std::pair<std::string, std::string>> files;
  std::vector<std::string> folders{"/"};
  while (!folders.empty()) {
    const std::string folder = std::move(folders.back());
    folders.pop_back();
    gphoto2::ListPtr names = gphoto2::new_list(context);
    context.check(
        gp_camera_folder_list_files(impl.camera, folder.c_str(), names.get(), context.get()),
        "list the files in folder '" + folder + "'");
    for (int i = 0, n = gp_list_count(names.get()); i < n; ++i) {
      const char* name = nullptr;
      context.check(gp_list_get_name(names.get(), i, &name), "read a file listing");
      files.emplace_back(folder, name);
    }
    gphoto2::ListPtr subfolders = gphoto2::new_list(context);
    context.check(
        gp_camera_folder_list_folders(impl.camera, folder.c_str(), subfolders.get(), context.get()),
        "list the folders in folder '" + folder + "'");
    // Pushed in reverse so that folders are visited in listing order.
    for (int i = gp_list_count(subfolders.get()) - 1; i >= 0; --i) {
      const char* name = nullptr;
      context.check(gp_list_get_name(subfolders.get(), i, &name), "read a folder listing");
      folders.push_back(folder == "/" ? "/" + std::string(name) : folder + "/" + name);
    }
  }
  return files;
}

DownloadedFile download(GphotoCamera::Impl& impl, const std::string& folder,
                        const std::string& name) {
  Context& context = impl.context;
  const std::string what = "download '" + folder + (folder == "/" ? "" : "/") + name + "'";
  CameraFile* raw_file = nullptr;
  context.check(gp_file_new(&raw_file), what);
  gphoto2::FilePtr file(raw_file);
  context.check(gp_camera_file_get(impl.camera, folder.c_str(), name.c_str(), GP_FILE_TYPE_NORMAL,
                                   file.get(), context.get()),
                what);
  const char* data = nullptr;
  unsigned long size = 0;
  context.check(gp_file_get_data_and_size(file.get(), &data, &size), what);
  DownloadedFile result{.folder = folder, .name = name, .bytes = {}, .size_bytes = size};
  if (size > 0)
    result.bytes.assign(data, data + size);
  spdlog::debug("{}: downloaded {}/{} ({} bytes)", context.label(), folder, name, size);
  return result;
}

// Downloads the file unless it is known already.
void take_if_new(GphotoCamera::Impl& impl, const std::string& folder, const std::string& name,
                 std::vector<DownloadedFile>& out) {
  if (!impl.known_files.emplace(folder, name).second)
    return;
  out.push_back(download(impl, folder, name));
}

std::vector<DownloadedFile> collect_by_listing(GphotoCamera::Impl& impl, std::int64_t deadline_ns) {
  std::vector<DownloadedFile> found;
  std::int64_t stop_ns = deadline_ns;
  for (;;) {
    const std::size_t before = found.size();
    for (const auto& [folder, name] : list_all_files(impl))
      take_if_new(impl, folder, name, found);
    std::int64_t now_ns = monotonic_now_ns();
    if (found.size() > before)
      stop_ns = std::min(deadline_ns, now_ns + ms_to_ns(impl.options.settle_ms));
    if (now_ns >= stop_ns)
      return found;
    const std::int64_t wait_ns =
        std::min(stop_ns - now_ns, ms_to_ns(impl.options.poll_interval_ms));
    std::this_thread::sleep_for(std::chrono::nanoseconds(wait_ns));
  }
}

// Returns false (having found nothing) when the camlib does not support events and the
// mode is automatic: the caller falls back to listings.
bool collect_by_events(GphotoCamera::Impl& impl, std::int64_t deadline_ns,
                       std::vector<DownloadedFile>& found) {
  std::int64_t stop_ns = deadline_ns;
  for (;;) {
    const std::int64_t remaining_ms =
        std::clamp<std::int64_t>((stop_ns - monotonic_now_ns()) / 1'000'000, 0, INT_MAX);
    CameraEventType type = GP_EVENT_UNKNOWN;
    void* data = nullptr;
    const int result = gp_camera_wait_for_event(impl.camera, static_cast<int>(remaining_ms), &type,
                                                &data, impl.context.get());
    if (result == GP_ERROR_NOT_SUPPORTED && impl.options.detection == NewFileDetection::automatic) {
      impl.context.take_last_error();
      spdlog::info("{}: reports no file events; finding new files by listing",
                   impl.context.label());
      impl.options.detection = NewFileDetection::listing;
      return false;
    }
    impl.context.check(result, "wait for camera events");
    // Every event but TIMEOUT and CAPTURE_COMPLETE carries malloc'd data that we own.
    std::unique_ptr<void, decltype(&std::free)> owned(data, &std::free);
    if (impl.options.detection == NewFileDetection::automatic) {
      impl.options.detection = NewFileDetection::events;
    }
    if (type == GP_EVENT_FILE_ADDED && data != nullptr) {
      const auto* path = static_cast<const CameraFilePath*>(data);
      const std::size_t before = found.size();
      take_if_new(impl, path->folder, path->name, found);
      if (found.size() > before) {
        stop_ns = std::min(deadline_ns, monotonic_now_ns() + ms_to_ns(impl.options.settle_ms));
      }
    }
    if (monotonic_now_ns() >= stop_ns && (type == GP_EVENT_TIMEOUT || remaining_ms == 0)) {
      return true;
    }
  }
}

// libgphoto2's camlib list, loaded once per process: loading dlopen()s every camlib, which
// takes a while (and longer under sanitizers); the list does not change while rigd runs.
CameraAbilitiesList* camlib_list(Context& context) {
  static std::mutex mutex;
  static gphoto2::AbilitiesListPtr list;
  const std::lock_guard lock(mutex);
  if (!list) {
    CameraAbilitiesList* loaded = nullptr;
    context.check(gp_abilities_list_new(&loaded), "allocate the camlib list");
    gphoto2::AbilitiesListPtr owned(loaded);
    context.check(gp_abilities_list_load(loaded, context.get()), "load the camlibs");
    list = std::move(owned);
  }
  return list.get();
}

// The index of `model` in the camlib list: its exact name, else a name that matches it
// without libgphoto2's mode suffix, preferring PTP ("Nikon DSC D100 (PTP mode)").
int find_model(CameraAbilitiesList* list, const std::string& model) {
  const int exact = gp_abilities_list_lookup_model(list, model.c_str());
  if (exact >= GP_OK)
    return exact;
  int found = GP_ERROR_MODEL_NOT_FOUND;
  for (int i = 0, n = gp_abilities_list_count(list); i < n; ++i) {
    CameraAbilities abilities{};
    if (gp_abilities_list_get_abilities(list, i, &abilities) < GP_OK)
      continue;
    if (!gphoto2::model_matches(abilities.model, model))
      continue;
    if (std::string_view(abilities.model).find("(PTP") != std::string_view::npos)
      return i;
    if (found < GP_OK)
      found = i;
  }
  return found;
}

}  // namespace

std::int64_t monotonic_now_ns() noexcept {
  timespec now{};
  ::clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<std::int64_t>(now.tv_sec) * 1'000'000'000 + now.tv_nsec;
}

GphotoCamera::Impl::~Impl() {
  if (camera == nullptr)
    return;
  if (initialised) {
    gp_camera_exit(camera, context.get());
    gp_camera_unref(camera);
  } else {
    // After a failed gp_camera_init libgphoto2 still counts the camera as in use, so
    // gp_camera_unref would leave it allocated; gp_camera_free releases it regardless.
    gp_camera_free(camera);
  }
}

GphotoCamera::GphotoCamera(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GphotoCamera::~GphotoCamera() = default;

std::unique_ptr<GphotoCamera> GphotoCamera::open(const std::string& id, const std::string& model,
                                                 const std::string& port, GphotoOptions options) {
  auto impl = std::make_unique<Impl>(gphoto2::camera_label(id, model, port));
  impl->id = id;
  impl->identity = {.model = model, .serial = "", .port = port};
  impl->options = options;
  Context& context = impl->context;

  CameraAbilitiesList* abilities_list = camlib_list(context);
  const int model_index = find_model(abilities_list, model);
  if (model_index < GP_OK) {
    throw Error(context.label() + ": libgphoto2 has no camera driver (camlib) for model '" + model +
                "' (" + std::to_string(gp_abilities_list_count(abilities_list)) +
                " models known; is the camlib package, libgphoto2-6, installed?)");
  }
  CameraAbilities abilities{};
  context.check(gp_abilities_list_get_abilities(abilities_list, model_index, &abilities),
                "read the camlib's abilities");
  impl->identity.model = abilities.model;
  GPPortInfoList* port_list = nullptr;
  context.check(gp_port_info_list_new(&port_list), "allocate the port list");
  impl->ports.reset(port_list);
  context.check(gp_port_info_list_load(port_list), "load the port drivers");
  const int port_index = gp_port_info_list_lookup_path(port_list, port.c_str());
  if (port_index < GP_OK) {
    throw Error(context.label() + ": no such port '" + port + "': " +
                gp_result_as_string(port_index) + " (gphoto2 error " + std::to_string(port_index) +
                "; " + std::to_string(gp_port_info_list_count(port_list)) +
                " ports known; is the port driver, libgphoto2-port12, installed?)");
  }
  GPPortInfo port_info = nullptr;
  context.check(gp_port_info_list_get_info(port_list, port_index, &port_info),
                "read the port's description");
  // The directory camlib browses "/" on any port that is not disk:DIR; refuse that.
  if (std::string_view(abilities.id) == "directory") {
    if (port.rfind("disk:", 0) != 0) {
      throw Error(context.label() + ": the Directory Browse camlib needs a port 'disk:DIR', got '" +
                  port + "'");
    }
    const std::string dir = port.substr(5);
    if (!std::filesystem::is_directory(dir)) {
      throw Error(context.label() + ": no such port '" + port + "': directory '" + dir +
                  "' does not exist");
    }
  }

  context.check(gp_camera_new(&impl->camera), "allocate a camera");
  context.check(gp_camera_set_abilities(impl->camera, abilities), "select the camlib");
  context.check(gp_camera_set_port_info(impl->camera, port_info), "select the port");
  context.check(gp_camera_init(impl->camera, context.get()), "open the camera");
  impl->initialised = true;

  impl->identity.serial = gphoto2::read_serial(*impl);
  if (!impl->identity.serial.empty()) {
    context.set_label("camera '" + id + "' (" + model + " #" + impl->identity.serial + " on " +
                      port + ")");
  }
  // The baseline: whatever is on the card now is not new.
  for (auto& entry : list_all_files(*impl))
    impl->known_files.insert(std::move(entry));
  spdlog::info("{}: open, {} files on the camera", context.label(), impl->known_files.size());
  return std::unique_ptr<GphotoCamera>(new GphotoCamera(std::move(impl)));
}

const std::string& GphotoCamera::id() const noexcept {
  return impl_->id;
}
const CameraIdentity& GphotoCamera::identity() const noexcept {
  return impl_->identity;
}
NewFileDetection GphotoCamera::detection() const noexcept {
  return impl_->options.detection;
}

void GphotoCamera::configure(const CameraSettings& settings) {
  gphoto2::apply_settings(*impl_, settings);
}

std::vector<DownloadedFile> GphotoCamera::collect_new_files(std::int64_t deadline_ns) {
  std::vector<DownloadedFile> found;
  if (impl_->options.detection != NewFileDetection::listing &&
      collect_by_events(*impl_, deadline_ns, found)) {
    return found;
  }
  return collect_by_listing(*impl_, deadline_ns);
}

}  // namespace rv::firmware
