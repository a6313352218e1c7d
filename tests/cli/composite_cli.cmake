# rview render with [composite], rview batch and rview report html: command-line checks of bad
# input (included from tests/cli/CMakeLists.txt). The compositing itself is tested in
# rv_test_composite, the batch library in rv_test_batch, the report in rv_test_report, and all
# three end to end by tools/demo.sh (which tools/test.sh runs and checks).
set(RV_COMPOSITE_OUT ${RV_CLI_OUT}/composite)
file(MAKE_DIRECTORY ${RV_COMPOSITE_OUT})
set(RV_SCENE_HEAD "bundle = \"no-such-bundle\"\n[vehicle]\nbuiltin = \"tank\"\n[vehicle.coatings]\nhull = \"reference_grey\"\ntrack = \"reference_grey\"\nbarrel = \"reference_grey\"\n")
file(WRITE ${RV_COMPOSITE_OUT}/with-camera.toml "${RV_SCENE_HEAD}[camera]\nposition_m = [0, 0, 2]\nlook_at_m = [0, 10, 1]\nfov_deg = 20\nwidth_px = 8\nheight_px = 8\n[composite]\ncamera_azimuth_deg = 0\ncamera_depression_deg = 0.5\ncamera_height_m = 1.5\npixel = [10, 10]\nrange_m = 100\n")
rv_cli_test(composite_with_camera 1 "with-camera\\.toml:8:1: field 'camera'.*at-range camera"
  NO_FILE ${RV_COMPOSITE_OUT}/o1
  COMMAND ${RVIEW} render ${RV_COMPOSITE_OUT}/with-camera.toml -o ${RV_COMPOSITE_OUT}/o1)
file(WRITE ${RV_COMPOSITE_OUT}/one-pair.toml "${RV_SCENE_HEAD}[composite]\ncamera_azimuth_deg = 0\ncamera_depression_deg = 0.5\ncamera_height_m = 1.5\npixel = [10, 10]\nrange_m = 100\n[[composite.atmosphere.pairs]]\nnear = [0, 0, 4, 4]\nnear_range_m = 100\nfar = [0, 8, 4, 12]\nfar_range_m = 1000\n")
rv_cli_test(composite_one_pair 1 "one-pair\\.toml.*one pair cannot fit"
  NO_FILE ${RV_COMPOSITE_OUT}/o2
  COMMAND ${RVIEW} render ${RV_COMPOSITE_OUT}/one-pair.toml -o ${RV_COMPOSITE_OUT}/o2)
file(WRITE ${RV_COMPOSITE_OUT}/no-place.toml "${RV_SCENE_HEAD}[composite]\ncamera_azimuth_deg = 0\ncamera_depression_deg = 0.5\ncamera_height_m = 1.5\n")
rv_cli_test(composite_no_place 1 "no-place\\.toml.*field 'composite\\.pixel'.*no place"
  COMMAND ${RVIEW} render ${RV_COMPOSITE_OUT}/no-place.toml --plan)
file(WRITE ${RV_COMPOSITE_OUT}/twice.toml "${RV_SCENE_HEAD}[composite]\ncamera_azimuth_deg = 0\ncamera_depression_deg = 0.5\ncamera_height_m = 1.5\npixel = [1, 1]\nrange_m = 50\nlatitude_deg = 42.5\nlongitude_deg = -83\n")
rv_cli_test(composite_placed_twice 1 "twice\\.toml.*placed twice"
  COMMAND ${RVIEW} render ${RV_COMPOSITE_OUT}/twice.toml --plan)
file(WRITE ${RV_COMPOSITE_OUT}/no-green.toml "${RV_SCENE_HEAD}[composite]\ncamera_azimuth_deg = 0\ncamera_depression_deg = 0.5\ncamera_height_m = 1.5\npixel = [1, 1]\nrange_m = 50\n[bands]\nvisible = [\"R\", \"B\"]\n")
rv_cli_test(composite_needs_rgb 1 "no-green\\.toml.*bands\\.visible.*no G"
  COMMAND ${RVIEW} render ${RV_COMPOSITE_OUT}/no-green.toml --plan)
file(WRITE ${RV_COMPOSITE_OUT}/ok.toml "${RV_SCENE_HEAD}[composite]\ncamera_azimuth_deg = 0\ncamera_depression_deg = 0.5\ncamera_height_m = 1.5\npixel = [1, 1]\nrange_m = 50\n")
rv_cli_test(composite_missing_bundle 1 "no-such-bundle/bundle\\.json"
  NO_FILE ${RV_COMPOSITE_OUT}/o3
  COMMAND ${RVIEW} render ${RV_COMPOSITE_OUT}/ok.toml -o ${RV_COMPOSITE_OUT}/o3)

file(WRITE ${RV_COMPOSITE_OUT}/typo-batch.toml "scene = \"ok.toml\"\n[[axis]]\nkey = \"composite.range_m\"\nvalues = [100, 200]\nlable = \"range\"\n")
rv_cli_test(batch_unknown_key 1 "typo-batch\\.toml:5:1: field 'axis\\[0\\]\\.lable'"
  NO_FILE ${RV_COMPOSITE_OUT}/b1
  COMMAND ${RVIEW} batch ${RV_COMPOSITE_OUT}/typo-batch.toml -o ${RV_COMPOSITE_OUT}/b1)
file(WRITE ${RV_COMPOSITE_OUT}/batch.toml "scene = \"ok.toml\"\n[[axis]]\nkey = \"composite.range_m\"\nvalues = [100, 200]\n")
# Every item fails (the bundle is missing): each is a row of the manifest with its message,
# and the command exits 1 naming the manifest.
# (A fresh output folder each run: a batch refuses a folder that holds files.)
rv_cli_test(batch_failed_items 1 "2 item\\(s\\) failed"
  COMMAND sh -c "rm -rf '${RV_COMPOSITE_OUT}/b2' && '${RVIEW}' batch '${RV_COMPOSITE_OUT}/batch.toml' -o '${RV_COMPOSITE_OUT}/b2' && exit 0; status=$?; grep -q failed '${RV_COMPOSITE_OUT}/b2/manifest.csv' || exit 3; exit $status")
rv_cli_test(batch_help 0 "manifest" COMMAND ${RVIEW} batch --help)

rv_cli_test(report_html_missing_folder 1 "nowhere.*no such folder"
  COMMAND ${RVIEW} report html ${RV_COMPOSITE_OUT}/nowhere)
file(MAKE_DIRECTORY ${RV_COMPOSITE_OUT}/empty-run)
rv_cli_test(report_html_empty_folder 0 "10 sections, 0 images, [0-9]+ inputs not produced"
  COMMAND ${RVIEW} report html ${RV_COMPOSITE_OUT}/empty-run -o ${RV_COMPOSITE_OUT}/empty-report.html)
# rview demo runs the source tree's tools/demo.sh (the main job); --dry-run names it.
rv_cli_test(demo_dry_run 0 "\"script\": \".*/tools/demo\\.sh\""
  COMMAND ${RVIEW} --json demo --dry-run)

# A batch's images and numbers do not depend on how many items run at once (issue 21).
rv_cli_test(batch_jobs_same_images 0 "same images and numbers for 1 and 2 jobs"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/batch_jobs.sh ${RVIEW} ${RV_WRITE_TEST_BUNDLE} ${RV_COMPOSITE_OUT}/jobs)

# bundle-check reads the at-range frame as the compositor does: a truncated at-range.exr is not
# valid (issue 22 item 17).
rv_cli_test(bundle_check_truncated_at_range 1 "at-range\\.exr.*(Early end of file|cannot read)"
  COMMAND sh -c "rm -rf '${RV_COMPOSITE_OUT}/trunc' && '${RV_WRITE_TEST_BUNDLE}' '${RV_COMPOSITE_OUT}/trunc' --at-range && f='${RV_COMPOSITE_OUT}/trunc/at-range.exr' && truncate -s $(( $(stat -c %s \"$f\") / 2 )) \"$f\" && exec '${RVIEW}' bundle-check '${RV_COMPOSITE_OUT}/trunc'")
