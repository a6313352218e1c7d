// libgphoto2 leaks in ways this suite cannot avoid: each camlib it dlopen()s while loading
// the camlib list allocates in its static initialiser (call_init) and is dlclose()d again,
// and its USB port driver keeps libusb device lists (while gp_port_info_list_load lists the
// ports, and in gp_port_usb_find_device). CI runs the suites with detect_leaks=1; these
// suppressions, read by LeakSanitizer, name only those allocation sites, so leaks of the
// objects our driver owns (cameras, files, lists, widgets) are still reported. Frames of a
// dlclose()d module can only be walked with the slow unwinder, hence the option.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:call_init\n"
         "leak:gp_port_info_list_load\n"
         "leak:gp_port_usb_find_device\n";
}

extern "C" const char* __asan_default_options() {
  return "fast_unwind_on_malloc=0";
}
