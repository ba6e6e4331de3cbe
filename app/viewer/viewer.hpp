#pragma once
// The interactive viewer's state and UI (thesis 4.2): light fields on the
// left, tabs in the centre, the current algorithm's parameters on the right, a
// status bar at the bottom. draw() builds the whole UI inside an ImGui frame;
// the same code runs in the window (`lfview view`) and headless
// (`lfview shot`). Slow work runs on a RenderWorker; results are uploaded to
// textures at the start of the next frame.
#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "gl/gl_texture.hpp"
#include "lfview/view/view_transform.hpp"
#include "viewer/depth_map.hpp"
#include "viewer/light_field_entry.hpp"
#include "viewer/render_worker.hpp"
#include "viewer/tabs.hpp"

struct ImDrawList;

namespace lfapp {

struct ViewerOptions {
  bool deterministic = false;  // headless shots: hide timings, which differ run to run
};

class Viewer {
 public:
  // `wake` is called from the worker thread when a result is ready.
  Viewer(const ViewerOptions& options, std::function<void()> wake);
  ~Viewer();

  // --- Commands (the UI, the CLI and scripts); bad values throw lf::InputError.
  void add_source(const lf::LightFieldSource& source, bool select = true);
  void select(int index);
  void set_tab(Tab tab);
  // Sets a parameter of the current tab by its name in lf::param_table()
  // (old spellings too, with a note in the status bar). Out-of-range values
  // are refused with the valid range, as the UI's controls cannot reach them.
  void set_param(const std::string& name, const std::string& value);
  // The current light field's camera (one per light field: every tab
  // re-renders from it): "mi" (P or PxQ), "offset" (X,Y), "flip" (on/off).
  void set_camera(const std::string& key, const std::string& value);
  // Finds the current light field's grid (lfview calibrate, docs/calibrate.md)
  // and applies it, with the confidence in the status line.
  void find_grid();
  // Writes the current light field's camera file (docs/camera-format.md);
  // empty path: NAME.camera.json beside the image.
  void save_camera(const std::string& path);
  // The Open panel's fields, as the user types them: "path", "mi", "offset",
  // "flip" (on/off); then open_from_panel() as its Open button does.
  void set_open_field(const std::string& key, const std::string& value);
  void open_from_panel();
  void set_grid(bool on) { show_grid_ = on; }
  void set_compare(bool on, Tab b);
  void set_divider(double fraction);
  void set_fullscreen(bool on);
  void set_show_depth(bool on) { show_depth_ = on; }
  void set_show_confidence(bool on) { show_confidence_ = on; }
  void fit();
  // Zoom in screen pixels per image pixel of the current tab, about the view centre.
  void zoom_to(double pixel_zoom);
  void pan_by(double dx, double dy);
  // Saves the current tab's rendering as PNG plus a JSON sidecar.
  void save(const std::string& path);

  // --- Frame.
  void draw();
  // After the frame was presented: completes the change-to-frame timing.
  void after_frame();
  // Loading, rendering, or a result not yet on screen.
  bool busy() const;
  // A light field is being loaded.
  bool loading() const;
  // The error of the first light field that failed to load; empty if none.
  std::string load_error() const;
  // Blocks up to `ms` for the background work to finish (headless waits
  // without drawing frames nobody sees).
  void wait_for_worker(int ms) { worker_->wait_idle_for(ms); }
  // Seconds until the UI wants another frame without input (-1: none).
  double wake_after() const;
  bool fullscreen() const { return fullscreen_; }
  // Files dropped on the window: opened with the camera in the Open panel's fields.
  void drop_files(const std::vector<std::string>& paths);
  bool close_requested() const { return close_requested_; }

  // --- Timings of the latest parameter change (milliseconds).
  struct Timing {
    Tab tab = Tab::SSPB;
    // render: the rendering straight into RGBA8 (and any disparity
    // estimation); prepare: the depth tab's RGBA8 and mipmaps on the worker;
    // upload: to the GPU (and its mipmaps) on the UI thread.
    double render_ms = 0, prepare_ms = 0, upload_ms = 0, change_to_frame_ms = 0;
    bool valid = false;
  };
  Timing last_timing() const { return timing_; }
  std::string message() const { return message_; }
  Tab tab() const { return tab_; }

 private:
  struct Key {
    const lf::LightField* lf = nullptr;
    lf::RenderSettings settings;
    bool depth = false;       // the disparity map instead of the rendering
    bool confidence = false;  // with depth: the robust method's confidence instead of K
    bool operator==(const Key&) const = default;
  };
  struct TabResult {
    std::optional<Key> shown, requested;
    lf::ImageF image;           // the depth tab's colours (renderings go straight to `pixels`)
    lfgl::TextureLevel pixels;  // a rendering as shown at 1:1 (RGBA8)
    DepthImage depth;           // when shown->depth
    // Keeps one earlier size's storage: switching a patch size back and forth
    // (an A/B look) then updates a texture in place instead of reallocating.
    lfgl::GlTexture texture{1};
    std::string error;
    double render_ms = 0;
  };
  struct Finished {
    Tab tab;
    Key key;
    lf::ImageF image;
    lfgl::TexturePixels
        pixels;  // prepared on the worker: the UI thread only copies them to the GPU
    DepthImage depth;
    std::string error;
    double render_ms = 0, prepare_ms = 0;
  };
  struct Loaded {
    int index;
    std::shared_ptr<const lf::LightField> lf;
    lfgl::TexturePixels raw;  // the lenslet image's texture, prepared on the worker
    std::string error;
  };
  struct Hover {
    bool active = false;
    Tab tab = Tab::LightField;
    lf::PixelPos pixel{0, 0};
  };
  struct Placed {  // what a tab shows and where it lies in the scene
    const lfgl::GlTexture* texture = nullptr;
    lf::ImagePlacement placement;
    int width = 0, height = 0;
  };

  LightFieldEntry* current();
  const LightFieldEntry* current() const;
  lf::RenderSettings& settings(Tab t);
  void start_load(int index);
  void on_loaded(int index, std::shared_ptr<const lf::LightField> lf);
  void request_renders();
  // Waits, at most kFreshRenderWaitMs after the change, for a visible tab's new rendering.
  void wait_for_fresh_renders();
  // The tab shows the rendering of its current settings (nothing pending).
  bool up_to_date(Tab t) const;
  void request(Tab t);
  void collect_results();
  Placed placed(Tab t) const;
  lf::Vec2 scene_size() const;
  void mark_changed(Tab t);
  Key key_of(const LightFieldEntry& e, Tab t) const;  // what tab t shows now
  bool shows_depth(Tab t) const { return t == Tab::Depth || (show_depth_ && is_all_in_focus(t)); }
  void draw_depth_legend(ImDrawList* dl, const DepthImage& d, float x, float y);

  // Panels (viewer_panels.cpp, param_panel.cpp, image_view.cpp).
  void draw_toolbar();
  void draw_file_panel();
  void draw_param_panel();
  void draw_params_for(Tab t, const char* id);
  void draw_status_bar();
  void draw_centre();
  void draw_view(float x, float y, float w, float h);
  void draw_image(ImDrawList* dl, Tab t, float x0, float y0, float x1, float y1, float clip_x0,
                  float clip_x1);
  void draw_grid_overlay(ImDrawList* dl, float x0, float y0, float x1, float y1);
  void handle_view_input(float x, float y, float w, float h);
  void handle_keys();
  std::string status_text() const;
  void save_from_ui();
  void open_from_ui(const std::string& path);
  void apply_camera(const lf::Camera& camera);
  void draw_camera_editor();
  void ensure_raw_texture();

  ViewerOptions options_;
  int max_texture_ = 16384;  // of the GL context current at construction
  std::function<void()> wake_;
  std::vector<LightFieldEntry> entries_;
  int selected_ = -1;
  Tab tab_ = Tab::SSPB, compare_tab_ = Tab::DB;
  Tab overlay_tab_ = Tab::SSPB;  // whose blocks the grid overlay shows: the last algorithm tab
  bool force_tab_ = true;        // select tab_ in the tab bar on the next frame
  bool compare_ = false, show_grid_ = true, fullscreen_ = false, show_depth_ = false;
  bool show_confidence_ = false;  // Depth tab: confidence (gray, 0 black .. 1 white) instead of K
  bool close_requested_ = false;
  double divider_ = 0.5;
  std::atomic<float> progress_{-1};  // of the running estimation; < 0 when none
  std::array<TabResult, kTabCount> results_;
  lfgl::GlTexture raw_texture_;
  const lf::LightField* raw_for_ = nullptr;

  // Zoom and pan, shared by every tab.
  lf::ViewTransform view_;
  bool fit_mode_ = true;  // refit when the view's size changes until the user zooms or pans
  lf::Vec2 view_size_{0, 0};
  std::vector<std::function<void()>> pending_view_ops_;
  enum class Drag { None, Pan, Divider } drag_ = Drag::None;
  bool dragged_ = false;
  Hover hover_;

  std::string path_input_, pitch_input_, origin_input_, save_input_ = "lfview-rendering.png",
                                                        message_;
  bool flip_input_ = false;
  // The Light field tab's camera editor, applied on Enter or when a field is left.
  std::string camera_pitch_, camera_origin_;
  const lf::LightField* camera_for_ = nullptr;  // whose camera the editor's texts show

  // Results and loads from the worker (guarded by mailbox_mutex_).
  mutable std::mutex mailbox_mutex_;
  std::vector<Finished> finished_;
  std::vector<Loaded> loaded_;
  std::vector<std::pair<int, std::string>>
      failed_;  // worker slot, message: a task's stray exception

  // Change-to-frame timing.
  using Clock = std::chrono::steady_clock;
  std::array<std::optional<Clock::time_point>, kTabCount> changed_at_;
  std::optional<Timing> timing_pending_;
  Timing timing_;

  std::unique_ptr<RenderWorker> worker_;  // last: joined first on destruction
};

}  // namespace lfapp
