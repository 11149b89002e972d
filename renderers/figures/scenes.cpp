// The 3-D figure kinds: the rig (rig_view, snapshot, filmstrip, multi_exposure, animation) and
// the attractor on the drive-phase torus (attractor_3d), rendered off-screen by renderers/scene
// and placed as pictures in plot Axes with 2-D labels at projected points; and the signal-flow
// diagram of the measurement chain (signal_flow), drawn with the 2-D layer alone. The rig_view
// kind's rows of the panel table are here too.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <stdexcept>

#include "core/analysis/strobe.hpp"
#include "core/analysis/summaries/constant.hpp"
#include "core/analysis/summaries/summary_of.hpp"
#include "core/analysis/tables.hpp"
#include "core/io/atomic_file.hpp"
#include "core/model/drive.hpp"
#include "renderers/figures/panels.hpp"
#include "renderers/scene/animation.hpp"
#include "renderers/scene/phase_scene.hpp"
#include "renderers/scene/render.hpp"
#include "renderers/scene/rig_scene.hpp"

namespace magpend::figures {
namespace {

using namespace detail;
using scene::Vec3;

constexpr double kTwoPi = 2.0 * std::numbers::pi;
const plot::Rgba kLabel = plot::FromHex(0x1F2328);

double Param(const nlohmann::json& result, const char* key, double fallback) {
  const nlohmann::json& p = result.value("parameters", nlohmann::json::object());
  if (!p.contains(key) || !p[key].contains("value") || !p[key]["value"].is_number())
    return fallback;
  return p[key]["value"].get<double>();
}

scene::RigGeometry Geometry(const nlohmann::json& result) {
  scene::RigGeometry g;
  g.ell_m = Param(result, "ell_m", g.ell_m);
  g.gap_m = Param(result, "r_m", g.gap_m);
  g.alpha_rad = Param(result, "alpha_rad", g.alpha_rad);
  return g;
}

// The coil currents of the experiment's drive at time t (evaluating the drive, not the model).
Currents CurrentsAt(const nlohmann::json& result, double t) {
  const nlohmann::json& d = result.value("drive", nlohmann::json::object());
  if (d.value("kind", "") == "sine") {
    return SineDrive(d.value("amplitude_1_a", 0.0), d.value("amplitude_2_a", 0.0),
                     d.value("frequency_hz", 1.0), d.value("phase_rad", 0.0))
        .At(t);
  }
  return {d.value("current_1_a", 0.0), d.value("current_2_a", 0.0)};
}

double DriveFrequency(const nlohmann::json& result) {
  const nlohmann::json& d = result.value("drive", nlohmann::json::object());
  return d.value("kind", "") == "sine" ? d.value("frequency_hz", 0.0) : 0.0;
}

// The picture size of one panel: the spec's page split among its panels, at its dpi.
struct PanelSize {
  int width_px, height_px, supersample;
};
PanelSize Size(const RenderSpec& r) {
  const double panels = std::max<double>(1.0, static_cast<double>(r.figures.size()));
  const int w = std::clamp(static_cast<int>(r.width_mm / panels / 25.4 * r.dpi), 64, 1800);
  const int h = std::clamp(static_cast<int>((r.height_mm - 9.0) / 25.4 * r.dpi), 64, 1800);
  const int s = std::clamp(4096 / std::max(w, h), 1, r.scene.supersample);
  return {w, h, s};
}

double Or(double v, double fallback) { return std::isnan(v) ? fallback : v; }

// The picture fills the panel (no frame, no ticks); data units are its pixels, y up.
void Picture(plot::Axes* ax, const plot::RasterImage& img) {
  ax->frame = false;
  ax->equal_aspect = true;
  ax->x.margin = ax->y.margin = 0.0;
  ax->x.min = 0.0, ax->x.max = img.width;
  ax->y.min = 0.0, ax->y.max = img.height;
  ax->Add(plot::Image{.width = img.width,
                      .height = img.height,
                      .argb = img.pixels,
                      .x_min = 0.0,
                      .x_max = static_cast<double>(img.width),
                      .y_min = 0.0,
                      .y_max = static_cast<double>(img.height)});
}

void Label(plot::Axes* ax, const scene::Camera& cam, const Vec3& p, int w, int h,
           const std::string& markup, double dx_px, double dy_px, plot::HAlign ha, plot::VAlign va,
           double size_pt = 0.0) {
  const Vec3 q = scene::Project(cam, p, w, h);
  // A point out of the picture (a close-up) gets no label: it would name nothing drawn.
  if (!q.allFinite() || q.x() < 0 || q.x() > w || q.y() < 0 || q.y() > h) return;
  ax->Add(plot::Text{.markup = markup,
                     .x = q.x() + dx_px,
                     .y = h - q.y() + dy_px,
                     .h_align = ha,
                     .v_align = va,
                     .size_pt = size_pt,
                     .color = kLabel,
                     .placement = plot::Placement::kShift});
}

// The rig's camera: the whole rig, or (focus) the coils and the magnet's reach; the same for
// every frame of a run, so poses compare.
scene::Camera RigCamera(const RenderSpec& r, const scene::RigGeometry& g, double aspect,
                        const std::vector<double>& thetas = {}) {
  scene::Camera cam;
  cam.azimuth_deg = Or(r.scene.azimuth_deg, -25.0);
  cam.elevation_deg = Or(r.scene.elevation_deg, 12.0);
  cam.fov_deg = r.scene.fov_deg;
  cam.zoom = r.scene.zoom;
  scene::Scene framing;
  if (r.scene.focus != "rig") {
    // The coils (one or both) and the magnet at the angles it reaches near them.
    const std::string prefix =
        r.scene.focus == "coils" ? "coil" : "coil " + r.scene.focus.substr(5);
    const scene::Scene frame = scene::BuildRigFrame(g, {}, {.current_hints = false});
    for (const scene::SceneObject& o : frame.objects)
      if (o.name.rfind(prefix, 0) == 0 && o.name.find("mount") == std::string::npos)
        framing.objects.push_back(o);
    std::vector<double> reach = {-(g.alpha_rad + 0.25), 0.0, g.alpha_rad + 0.25};
    if (r.scene.focus == "coil_1") reach = {g.alpha_rad - 0.3, g.alpha_rad + 0.15};
    if (r.scene.focus == "coil_2") reach = {-g.alpha_rad + 0.3, -g.alpha_rad - 0.15};
    reach.insert(reach.end(), thetas.begin(), thetas.end());
    for (double th : reach)
      framing.Add(scene::Sphere(scene::MagnetCentre(g, th), 0.3 * g.PartScale(), 4, 8),
                  plot::colors::kGrey, "reach");
  } else {
    framing = scene::BuildRigScene(g, {}, {.current_hints = false});
  }
  return scene::FitCamera(framing, cam, aspect);
}

scene::RigStyle Style(const RenderSpec& r) {
  scene::RigStyle st;
  st.current_hints = r.scene.current_hints;
  return st;
}

// θ(t) of one run: a trajectory, or initial state `response` of a forced response (its sampled
// window), with what the multi-exposure needs.
struct Motion {
  std::vector<double> t_s, theta_rad;
  double period_s = 0.0;  // drive period (0: not driven)
  int period_code = 0;    // forced responses: the period class (0: unknown)
  std::string what;       // "(θ₀, θ̇₀) = (0.57, 8.14)"
  double start_s = 0.0;   // where the drawn span starts: a forced response's window, the last
                          // drive period of a driven trajectory, else the run's start
};

Motion ReadMotion(const std::filesystem::path& dir, const nlohmann::json& result,
                  const RenderSpec& r) {
  Motion m;
  // A trajectory's one run, or one of a forced response's runs (its responses table).
  const bool trajectory = HasTable(result, tables::kTrajectory.name);
  const double f = DriveFrequency(result);
  m.period_s = f > 0.0 ? 1.0 / f : 0.0;
  if (trajectory) {
    const Table tr = ReadTable(dir, result, tables::kTrajectory);
    const std::size_t ct = ColumnIndex(tr, "t_s"), cth = ColumnIndex(tr, "theta_rad");
    for (const auto& row : tr.rows) m.t_s.push_back(row[ct]), m.theta_rad.push_back(row[cth]);
  } else {
    const Table resp = ReadTable(dir, result, tables::kResponses);
    const int n = static_cast<int>(resp.rows.size());
    if (r.scene.response >= n)
      throw std::invalid_argument("render.scene.response " + std::to_string(r.scene.response) +
                                  ": the experiment has " + std::to_string(n) +
                                  " initial states (0 to " + std::to_string(n - 1) + ")");
    const auto& row = resp.rows[static_cast<std::size_t>(r.scene.response)];
    m.period_code = static_cast<int>(row[ColumnIndex(resp, "period_code")]);
    m.what = "(θ<sub>0</sub>, θ\u0307<sub>0</sub>) = (" + Num(row[1]) + ", " + Num(row[2]) + ")";
    const auto sel = Select(ReadTable(dir, result, tables::kPortrait), "ic", r.scene.response,
                            {"t_s", "theta_rad"});
    m.t_s = sel[0];
    m.theta_rad = sel[1];
  }
  if (m.t_s.size() < 2) throw std::invalid_argument("the run has fewer than two samples to draw");
  m.start_s = m.t_s.front();
  if (trajectory && m.period_s > 0.0)
    m.start_s = std::max(m.t_s.front(), m.t_s.back() - m.period_s);
  return m;
}

double ThetaAt(const Motion& m, double t) {
  const auto it = std::lower_bound(m.t_s.begin(), m.t_s.end(), t);
  if (it == m.t_s.begin()) return m.theta_rad.front();
  if (it == m.t_s.end()) return m.theta_rad.back();
  const std::size_t k = static_cast<std::size_t>(it - m.t_s.begin());
  const double a = (t - m.t_s[k - 1]) / (m.t_s[k] - m.t_s[k - 1]);
  return m.theta_rad[k - 1] + a * (m.theta_rad[k] - m.theta_rad[k - 1]);
}

// The span one picture covers: the orbit's period (n drive periods for period n, up to 4; one
// for chaos), or the whole run when not driven.
double Span(const Motion& m) {
  if (m.period_s <= 0.0) return m.t_s.back() - m.start_s;
  const int n = m.period_code >= 1 && m.period_code <= 4 ? m.period_code : 1;
  return std::min(n * m.period_s, m.t_s.back() - m.start_s);
}

// The smallest and largest θ over the drawn span, so that the camera keeps the magnet in view.
std::vector<double> Reach(const Motion& m) {
  const double end = m.start_s + Span(m);
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = 0; i < m.t_s.size(); ++i) {
    if (m.t_s[i] < m.start_s - 1e-9 || m.t_s[i] > end + 1e-9) continue;
    lo = std::min(lo, m.theta_rad[i]);
    hi = std::max(hi, m.theta_rad[i]);
  }
  if (!(hi >= lo)) return {};
  return {lo, hi};
}

std::vector<double> Instants(const Motion& m, const std::vector<double>& given, int count) {
  if (!given.empty()) {
    for (double t : given)
      if (t < m.t_s.front() - 1e-9 || t > m.t_s.back() + 1e-9)
        throw std::invalid_argument("render.scene.times_s: " + Num(t) +
                                    " s is outside the drawn run [" + Num(m.t_s.front()) + ", " +
                                    Num(m.t_s.back()) + "] s");
    return given;
  }
  std::vector<double> out;
  const double span = Span(m);
  // A periodic span leaves out its end (it is its start again); a plain run includes it.
  const int div = m.period_s > 0.0 ? count : std::max(count - 1, 1);
  for (int k = 0; k < count; ++k) out.push_back(m.start_s + span * k / div);
  return out;
}

std::string Num3(double v) { return Num(v, 3); }

std::string SecondsText(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", t);
  return std::string(buf) + " s";
}

plot::RasterImage RigFrame(const nlohmann::json& result, const RenderSpec& r,
                           const scene::RigGeometry& g, const scene::Camera& cam, double theta,
                           double t, int w, int h, int ss) {
  const Currents c = CurrentsAt(result, t);
  const scene::Scene s = scene::BuildRigScene(g, {theta, c.i1_a, c.i2_a}, Style(r));
  return scene::RenderScene(s, cam, {.width_px = w, .height_px = h, .supersample = ss});
}

// What the coil hints mean, at the panel's top right (the backdrop above the board; moved off
// the drawing like the other labels where something reaches there).
void AddHintLegend(plot::Axes* ax) {
  ax->Add(plot::Text{.markup =
                         "coil current: <span foreground='#E8590C'>●</span> i &gt; 0 (repels)  "
                         "<span foreground='#1C6DD0'>●</span> i &lt; 0 (attracts)",
                     .x = 0.99,
                     .y = 0.99,
                     .coords = plot::Coords::kAxes,
                     .h_align = plot::HAlign::kRight,
                     .v_align = plot::VAlign::kTop,
                     .size_pt = 6.0,
                     .color = kLabel,
                     .placement = plot::Placement::kShift});
}

void RigViewPanel(const nlohmann::json& result, const RenderSpec& r, plot::Axes* ax) {
  const scene::RigGeometry g = Geometry(result);
  const double theta = SummaryOf<RigViewSummary>(result).theta_rad;
  const Currents c = CurrentsAt(result, 0.0);
  const PanelSize ps = Size(r);
  scene::RigStyle st = Style(r);
  st.guides = true;
  const scene::Scene s = scene::BuildRigScene(g, {theta, c.i1_a, c.i2_a}, st);
  const scene::Camera cam = RigCamera(r, g, static_cast<double>(ps.width_px) / ps.height_px);
  Picture(ax, scene::RenderScene(s, cam, {ps.width_px, ps.height_px, ps.supersample}));
  const scene::RigAnchors a = scene::Anchors(g, theta);
  const int w = ps.width_px, h = ps.height_px;
  using plot::HAlign;
  using plot::VAlign;
  const double off = 0.012 * w;
  Label(ax, cam, a.pivot, w, h, "O (pivot)", -2 * off, off, HAlign::kRight, VAlign::kBottom);
  Label(ax, cam, a.magnet, w, h, "magnet", 2.5 * off, 0, HAlign::kLeft, VAlign::kCenter);
  Label(ax, cam, a.coil_back[0], w, h, "coil 1 (B)", off, -off, HAlign::kLeft, VAlign::kTop);
  Label(ax, cam, a.coil_back[1], w, h, "coil 2 (C)", -off, -off, HAlign::kRight, VAlign::kTop);
  if (r.scene.focus == "rig") {
    Label(ax, cam, a.alpha_arc_mid[0], w, h, "α", 0, -off, HAlign::kCenter, VAlign::kTop);
    Label(ax, cam, a.alpha_arc_mid[1], w, h, "α", 0, -off, HAlign::kCenter, VAlign::kTop);
    Label(ax, cam, 0.55 * a.magnet, w, h, "ℓ", off, 0, HAlign::kLeft, VAlign::kCenter);
  }
  AddHintLegend(ax);
  ax->title = r.title.empty() ? "θ = " + Num(theta) + " rad, I<sub>1</sub> = " + Num(c.i1_a) +
                                    " A, I<sub>2</sub> = " + Num(c.i2_a) + " A"
                              : r.title;
}

std::string MotionTitle(const nlohmann::json& result, const Motion& m) {
  if (HasTable(result, tables::kTrajectory.name)) return "";  // a trajectory: no drive to name
  return ForcedTitle(result) + (m.period_code > 0 ? ", " + PeriodCodeName(m.period_code) : "");
}

void SnapshotPanel(const std::filesystem::path& dir, const nlohmann::json& result,
                   const RenderSpec& r, plot::Axes* ax) {
  const Motion m = ReadMotion(dir, result, r);
  // Unless given: a quarter period into the span, where sine currents peak.
  const double t = !r.scene.times_s.empty()
                       ? Instants(m, r.scene.times_s, 1).front()
                       : m.start_s + 0.25 * (m.period_s > 0 ? m.period_s : 0.0);
  const PanelSize ps = Size(r);
  const scene::RigGeometry g = Geometry(result);
  const scene::Camera cam =
      RigCamera(r, g, static_cast<double>(ps.width_px) / ps.height_px, Reach(m));
  Picture(ax,
          RigFrame(result, r, g, cam, ThetaAt(m, t), t, ps.width_px, ps.height_px, ps.supersample));
  const Currents c = CurrentsAt(result, t);
  const std::string title = r.title.empty() ? MotionTitle(result, m) : r.title;
  ax->title = (title.empty() ? "" : title + "\n") + "<small>t = " + SecondsText(t) +
              ", θ = " + Num3(ThetaAt(m, t)) + " rad, i<sub>1</sub> = " + Num3(c.i1_a) +
              " A, i<sub>2</sub> = " + Num3(c.i2_a) + " A</small>";
  AddHintLegend(ax);
}

void FilmstripPanel(const std::filesystem::path& dir, const nlohmann::json& result,
                    const RenderSpec& r, plot::Axes* ax) {
  const Motion m = ReadMotion(dir, result, r);
  const std::vector<double> times = Instants(m, r.scene.times_s, r.scene.frames);
  const int n = static_cast<int>(times.size());
  const PanelSize ps = Size(r);
  const int band = std::max(12, ps.height_px / 9);  // the time labels' strip
  const int fw = std::max(16, ps.width_px / n), fh = std::max(16, ps.height_px - band);
  const scene::RigGeometry g = Geometry(result);
  const scene::Camera cam = RigCamera(r, g, static_cast<double>(fw) / fh, Reach(m));
  plot::RasterImage strip;
  strip.width = fw * n;
  strip.height = fh + band;
  strip.pixels.assign(static_cast<std::size_t>(strip.width) * strip.height, 0xFFFFFFFFu);
  for (int k = 0; k < n; ++k) {
    const plot::RasterImage f =
        RigFrame(result, r, g, cam, ThetaAt(m, times[k]), times[k], fw, fh, ps.supersample);
    for (int y = 0; y < fh; ++y)
      for (int x = 0; x < fw; ++x)
        strip.pixels[static_cast<std::size_t>(y) * strip.width + k * fw + x] =
            x == 0 && k > 0 ? 0xFFFFFFFFu : f.At(x, y);
  }
  Picture(ax, strip);
  for (int k = 0; k < n; ++k) {
    ax->Add(plot::Text{.markup = "t = " + SecondsText(times[k]),
                       .x = (k + 0.5) * fw,
                       .y = band * 0.5,
                       .h_align = plot::HAlign::kCenter,
                       .v_align = plot::VAlign::kCenter,
                       .size_pt = n > 6 ? 6.0 : 7.0,
                       .color = kLabel});
  }
  ax->title = r.title.empty() ? MotionTitle(result, m) : r.title;
}

void MultiExposurePanel(const std::filesystem::path& dir, const nlohmann::json& result,
                        const RenderSpec& r, plot::Axes* ax) {
  const Motion m = ReadMotion(dir, result, r);
  const std::vector<double> times = Instants(m, {}, r.scene.exposures);
  const PanelSize ps = Size(r);
  const scene::RigGeometry g = Geometry(result);
  const scene::Camera cam =
      RigCamera(r, g, static_cast<double>(ps.width_px) / ps.height_px, Reach(m));
  scene::RigStyle st = Style(r);
  st.current_hints = false;  // the currents change over the exposures
  scene::Scene s = scene::BuildRigFrame(g, {}, st);
  // The magnet's path over the span, then the ghosts, fading in with time.
  std::vector<Vec3> path;
  const double t0 = m.start_s, span = Span(m);
  for (int i = 0; i <= 400; ++i)
    path.push_back(scene::MagnetCentre(g, ThetaAt(m, t0 + span * i / 400.0)) +
                   Vec3(0, -0.32 * g.PartScale(), 0));
  scene::Material trail;
  trail.lit = false;
  trail.color = plot::FromHex(0x7B1F1F);
  s.Add(scene::Tube(path, 0.04 * g.PartScale(), {}, 6), trail, "magnet path");
  const int n = static_cast<int>(times.size());
  for (int k = 0; k < n; ++k)
    scene::AddPendulum(&s, g, ThetaAt(m, times[k]), 0.2 + 0.6 * (k + 1) / n);
  // A period-n orbit's stroboscopic poses (t = t0 + kT), opaque.
  const bool strobe = m.period_s > 0.0 && m.period_code >= 1 && m.period_code <= 4;
  if (strobe)
    for (int k = 0; k < m.period_code; ++k)
      scene::AddPendulum(&s, g, ThetaAt(m, t0 + k * m.period_s));
  Picture(ax, scene::RenderScene(s, cam, {ps.width_px, ps.height_px, ps.supersample}));
  std::string note = std::to_string(n) + " exposures over " + Num3(span) + " s";
  if (strobe) note += "; opaque: strobe pose" + std::string(m.period_code > 1 ? "s" : "");
  if (!m.what.empty()) note = m.what + "\n" + note;
  const std::string title = r.title.empty() ? MotionTitle(result, m) : r.title;
  ax->title = (title.empty() ? "" : title + "\n") + "<small>" + note + "</small>";
}

void AttractorPanel(const std::filesystem::path& dir, const nlohmann::json& result,
                    const RenderSpec& r, plot::Axes* ax) {
  const double f = DriveFrequency(result);
  if (!(f > 0.0)) throw std::invalid_argument("attractor_3d needs a sinusoidal drive");
  const double T = 1.0 / f;
  const Table resp = ReadTable(dir, result, tables::kResponses);
  const Table portrait = ReadTable(dir, result, tables::kPortrait);
  const Table strobe = ReadTable(dir, result, tables::kStrobe);
  std::vector<scene::PhaseOrbit> orbits;
  for (std::size_t k = 0; k < resp.rows.size(); ++k) {
    const auto p =
        Select(portrait, "ic", static_cast<double>(k), {"t_s", "theta_rad", "velocity_rad_per_s"});
    if (p[0].empty()) continue;
    const double from = p[0].back() - r.scene.periods * T - 1e-9;
    scene::PhaseOrbit o;
    for (std::size_t i = 0; i < p[0].size(); ++i) {
      if (p[0][i] < from) continue;
      o.phase_rad.push_back(std::fmod(kTwoPi * f * p[0][i], kTwoPi));
      o.theta_rad.push_back(p[1][i]);
      o.velocity_rad_per_s.push_back(p[2][i]);
    }
    const auto st =
        Select(strobe, "ic", static_cast<double>(k), {"t_s", "theta_rad", "velocity_rad_per_s"});
    for (std::size_t i = 0; i < st[0].size(); ++i)
      if (st[0][i] >= from) o.strobe.push_back({st[1][i], st[2][i]});
    o.color = ResponseColor(r, k);
    // Lit black shows only highlights; a dark grey keeps its shape.
    if (o.color.r + o.color.g + o.color.b < 0.1) o.color = plot::FromHex(0x2B2B2B);
    orbits.push_back(std::move(o));
  }
  scene::PhaseAnchors at;
  const scene::Scene s = scene::BuildPhaseScene(orbits, {}, &at);
  const PanelSize ps = Size(r);
  scene::Camera cam;
  cam.azimuth_deg = Or(r.scene.azimuth_deg, -30.0);
  cam.elevation_deg = Or(r.scene.elevation_deg, 35.0);
  cam.fov_deg = r.scene.fov_deg;
  cam.zoom = r.scene.zoom;
  cam = scene::FitCamera(s, cam, static_cast<double>(ps.width_px) / ps.height_px, false);
  Picture(ax, scene::RenderScene(s, cam, {ps.width_px, ps.height_px, ps.supersample}));
  const int w = ps.width_px, h = ps.height_px;
  const double off = 0.01 * w;
  Label(ax, cam, at.theta_axis_end, w, h, "θ (±" + Num(at.theta_extent_rad) + " rad)", off, 0,
        plot::HAlign::kLeft, plot::VAlign::kCenter, 6.5);
  Label(ax, cam, at.velocity_axis_end, w, h,
        "θ\u0307 (±" + Num(at.velocity_extent_rad_per_s) + " rad/s)", 0, off, plot::HAlign::kCenter,
        plot::VAlign::kBottom, 6.5);
  Label(ax, cam, at.phase_arrow_tip, w, h, "ωt", -off, off, plot::HAlign::kRight,
        plot::VAlign::kBottom);
  // The key goes in a band under the picture (data y < 0), off the torus: one line of 6 pt type
  // per initial state, in picture pixels.
  const double line_px = 6.0 * 1.3 * r.dpi / 72.0;
  const double rows = static_cast<double>(resp.rows.size());
  ax->y.min = -(rows + 0.3) * line_px;
  double y = ax->y.min + 0.15 * line_px + (rows - 1) * line_px;
  for (std::size_t k = 0; k < resp.rows.size(); ++k) {
    const auto& row = resp.rows[k];
    const plot::Rgba c = ResponseColor(r, k);
    char hex[8];
    std::snprintf(hex, sizeof hex, "#%02X%02X%02X", static_cast<int>(std::lround(c.r * 255)),
                  static_cast<int>(std::lround(c.g * 255)),
                  static_cast<int>(std::lround(c.b * 255)));
    ax->Add(plot::Text{.markup = "<span foreground='" + std::string(hex) + "'>━</span> (" +
                                 Num(row[1]) + ", " + Num(row[2]) +
                                 "): " + PeriodCodeName(static_cast<int>(row[3])),
                       .x = 0.01 * w,
                       .y = y,
                       .v_align = plot::VAlign::kBottom,
                       .size_pt = 6.0,
                       .color = kLabel});
    y -= line_px;
  }
  ax->title = (r.title.empty() ? ForcedTitle(result) : r.title) + "\n<small>last " +
              std::to_string(r.scene.periods) +
              " periods; ● strobe points on the section ωt = 0</small>";
}

// A box of the signal-flow diagram: its lower left corner, size, text and fill.
struct FlowBox {
  double x, y, w, h;
  std::string text;
  plot::Rgba fill;
};

// Box `b`, filled and outlined in `edge`, its text centred.
void AddFlowBox(const FlowBox& b, plot::Rgba edge, plot::Axes* ax) {
  ax->Add(plot::FilledBand{.x = {b.x, b.x + b.w},
                           .y_low = {b.y, b.y},
                           .y_high = {b.y + b.h, b.y + b.h},
                           .color = b.fill});
  ax->Add(plot::Line{.x = {b.x, b.x + b.w, b.x + b.w, b.x, b.x},
                     .y = {b.y, b.y, b.y + b.h, b.y + b.h, b.y},
                     .color = edge,
                     .width_pt = 0.7});
  ax->Add(plot::Text{.markup = b.text,
                     .x = b.x + b.w / 2,
                     .y = b.y + b.h / 2,
                     .h_align = plot::HAlign::kCenter,
                     .v_align = plot::VAlign::kCenter,
                     .size_pt = 5.2,
                     .color = kLabel});
}

// An arrow between box edges in `edge`: horizontal (dx) or vertical (dy), head at (x1, y1), its
// label (when not "") beside it, above or below a horizontal one.
void AddFlowArrow(plot::Axes* ax, plot::Rgba edge, double x0, double y0, double x1, double y1,
                  const std::string& label, bool label_above) {
  ax->Add(plot::Line{.x = {x0, x1}, .y = {y0, y1}, .color = edge, .width_pt = 0.9});
  const double a = 1.6, hw = 1.1;
  if (y0 == y1) {
    const double sgn = x1 > x0 ? 1 : -1;
    const double xb = x1 - sgn * a;
    ax->Add(plot::FilledBand{
        .x = {std::min(xb, x1), std::max(xb, x1)},
        .y_low = sgn > 0 ? std::vector<double>{y1 - hw, y1} : std::vector<double>{y1, y1 - hw},
        .y_high = sgn > 0 ? std::vector<double>{y1 + hw, y1} : std::vector<double>{y1, y1 + hw},
        .color = edge});
  } else {
    const double sgn = y1 > y0 ? 1 : -1;
    const double yb = y1 - sgn * a;
    ax->Add(plot::FilledBand{
        .x = {x1 - hw, x1, x1 + hw},
        .y_low = sgn > 0 ? std::vector<double>{yb, yb, yb} : std::vector<double>{yb, y1, yb},
        .y_high = sgn > 0 ? std::vector<double>{yb, y1, yb} : std::vector<double>{yb, yb, yb},
        .color = edge});
  }
  if (!label.empty()) {
    const bool vertical = y0 != y1;
    ax->Add(plot::Text{.markup = label,
                       .x = (x0 + x1) / 2 + (vertical ? 1.2 : 0.0),
                       .y = (y0 + y1) / 2 + (vertical ? 0.0 : (label_above ? 0.8 : -0.8)),
                       .h_align = vertical ? plot::HAlign::kLeft : plot::HAlign::kCenter,
                       .v_align = vertical      ? plot::VAlign::kCenter
                                  : label_above ? plot::VAlign::kBottom
                                                : plot::VAlign::kTop,
                       .size_pt = 5.5,
                       .color = kLabel});
  }
}

// The measurement chain of the paper's rig (docs/model.md §6), as a loop of boxes: commands out
// along the top, the coils and the pendulum down the right, the encoder back along the bottom.
void SignalFlowPanel(plot::Axes* ax) {
  ax->frame = false;
  ax->x.min = 0, ax->x.max = 100, ax->y.min = 0, ax->y.max = 64;
  ax->x.margin = ax->y.margin = 0;
  const plot::Rgba edge = plot::FromHex(0x3C4048);
  const plot::Rgba cmd = plot::FromHex(0xFBE3D6), meas = plot::FromHex(0xDCEAF7),
                   phys = plot::FromHex(0xE8E8E8), pc = plot::FromHex(0xFFF4CC);
  const double bw = 22, bh = 13;
  const double cx[4] = {2, 27, 52, 77}, ry[3] = {50, 31, 12};
  const std::vector<FlowBox> boxes = {
      {cx[0], ry[0], bw, bh, "<b>LabVIEW</b>\nsine commands", pc},
      {cx[1], ry[0], bw, bh, "<b>NI DAQ</b>\nanalog out\nAO0, AO1", cmd},
      {cx[2], ry[0], bw, bh, "<b>OPA541</b> ×2\nvoltage → current", cmd},
      {cx[3], ry[0], bw, bh, "<b>KORAD 3305D</b>\n30 V, 5 A / ch", cmd},
      {cx[2], ry[1], bw, bh, "<b>coils 1, 2</b> at ±α\n22 mH, 10.6 Ω", cmd},
      {cx[2], ry[2], bw, bh, "<b>pendulum</b>\nNdFeB magnet,\nbrass shaft", phys},
      {cx[1], ry[2], bw, bh, "<b>HEDS-6140</b>\nencoder, 4000\ncounts / rev", meas},
      {cx[0], ry[2], bw, bh, "<b>NI DAQ</b>\ncounter input\n(quadrature)", meas},
      {cx[0], ry[1], bw, bh, "<b>LabVIEW</b> log\n.lvm: t, counts,\nI<sub>1</sub>, I<sub>2</sub>",
       pc},
  };
  for (const FlowBox& b : boxes) AddFlowBox(b, edge, ax);
  auto arrow = [&](double x0, double y0, double x1, double y1, const std::string& label,
                   bool label_above) {
    AddFlowArrow(ax, edge, x0, y0, x1, y1, label, label_above);
  };
  const double top = ry[0] + bh / 2, bottom = ry[2] + bh / 2;
  arrow(cx[0] + bw, top, cx[1], top, "", true);
  arrow(cx[1] + bw, top, cx[2], top, "", true);
  arrow(cx[3], top, cx[2] + bw, top, "", true);
  arrow(cx[2] + bw / 2, ry[0], cx[2] + bw / 2, ry[1] + bh, "i<sub>1</sub>, i<sub>2</sub>", true);
  arrow(cx[2] + bw / 2, ry[1], cx[2] + bw / 2, ry[2] + bh, "torque Γ(θ, t)", true);
  arrow(cx[2], bottom, cx[1] + bw, bottom, "", false);
  arrow(cx[1], bottom, cx[0] + bw, bottom, "", false);
  arrow(cx[0] + bw / 2, ry[2] + bh, cx[0] + bw / 2, ry[1], "counts", true);
  ax->Add(plot::Text{.markup =
                         "The virtual rig (<i>magpend rig</i>) simulates this chain\n"
                         "(coil L/R, supply limit, quantisation, jitter) and writes the same logs.",
                     .x = 50,
                     .y = 1.5,
                     .h_align = plot::HAlign::kCenter,
                     .v_align = plot::VAlign::kBottom,
                     .size_pt = 5.5,
                     .color = plot::FromHex(0x57606A)});
  ax->title = "measurement chain";  // its own title; the spec's names the rig panel
}

constexpr PanelEntry kScenePanels[] = {
    {"rig_view", "rig_view", ScenePanel},
    {"rig_view", "signal_flow", ScenePanel},
};

}  // namespace
namespace detail {

std::span<const PanelEntry> ScenePanels() { return kScenePanels; }

}  // namespace detail

std::string SceneRenderer() { return scene::RendererDescription(); }

void ScenePanel(const std::filesystem::path& dir, const nlohmann::json& result, const RenderSpec& r,
                const std::string& kind, plot::Axes* ax) {
  if (kind == "rig_view")
    RigViewPanel(result, r, ax);
  else if (kind == "signal_flow")
    SignalFlowPanel(ax);
  else if (kind == "snapshot")
    SnapshotPanel(dir, result, r, ax);
  else if (kind == "filmstrip")
    FilmstripPanel(dir, result, r, ax);
  else if (kind == "multi_exposure")
    MultiExposurePanel(dir, result, r, ax);
  else if (kind == "attractor_3d")
    AttractorPanel(dir, result, r, ax);
  else
    throw std::invalid_argument("unknown scene figure kind '" + kind + "'");
}

std::string WriteSceneAnimation(const std::filesystem::path& dir, const nlohmann::json& result,
                                const RenderSpec& r) {
  const Motion m = ReadMotion(dir, result, r);
  const int n = r.scene.animation_frames;
  const double span = Span(m);
  const scene::RigGeometry g = Geometry(result);
  const int w = 520, h = std::clamp(static_cast<int>(520.0 * r.height_mm / r.width_mm *
                                                     std::max<double>(1.0, r.figures.size())),
                                    240, 720);
  const scene::Camera cam = RigCamera(r, g, static_cast<double>(w) / h, Reach(m));
  std::vector<plot::RasterImage> frames;
  const int div = m.period_s > 0.0 ? n : n - 1;
  for (int k = 0; k < n; ++k) {
    const double t = m.start_s + span * k / div;
    frames.push_back(RigFrame(result, r, g, cam, ThetaAt(m, t), t, w, h, 2));
  }
  // Slow motion where real time would be faster than a browser shows (25 frames/s).
  const int frame_ms = std::clamp(static_cast<int>(std::lround(1000.0 * span / div)), 40, 2000);
  const std::string name = result.value("id", std::string("scene")) + ".webp";
  WriteFileAtomically(dir / name, scene::EncodeAnimatedWebp(frames, {.frame_ms = frame_ms}));
  return name;
}

}  // namespace magpend::figures
