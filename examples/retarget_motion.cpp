// retarget_motion (--robot FILE | --dataset-row ID | --humanoid) --motion FILE.bvh [--fps F]
//                 [--curation FILE] [--scale S] --out DIR
// Retargets a BVH motion onto a robot and writes, in DIR: joints.csv (the joint trajectory),
// joi_human.csv and joi_robot.csv (base, neck and the 6 JOI per frame, metres), metrics.txt and a
// self-contained viewer.html (human and robot stick figures side by side, play/pause, frame slider).
//  --robot FILE       a robot file (MJCF/URDF) curated in data/curation/<folder of FILE>.xml (or
//                     --curation): scored as the design decode(encode(robot)), in metres
//  --dataset-row ID   the row ID of data/robots_screw.csv (normalised units; --scale to view in metres)
//  --humanoid         the 20-joint test humanoid of tests/support (no dataset needed)
// The last stdout line is "PA-MPJPE_mm=<v> MPJPE_mm=<v> N_tot=<n> frames=<n>".
#include <cstdio>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "../tests/support/random_models.hpp"
#include "lego/design/curation.hpp"
#include "lego/design/decode.hpp"
#include "lego/design/screw_features.hpp"
#include "lego/io/load_robot.hpp"
#include "lego/core/number.hpp"
#include "lego/metrics/mpjpe.hpp"
#include "lego/pipeline/csv_table.hpp"
#include "lego/pipeline/objective.hpp"
#include "lego/retarget/human.hpp"
#include "lego/retarget/retarget.hpp"

namespace {

using namespace lego;

const char* const kUsage =
    "usage: retarget_motion (--robot FILE | --dataset-row ID | --humanoid) --motion FILE.bvh [--fps F]\n"
    "                       [--curation FILE] [--scale S] --out DIR\n";

struct Design {
  std::string name;
  kinematics::Model model;
  int n_tot = 0;
  double scale = 1;  // metres per normalised unit applied to the model (1: the model is as decoded)
};

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string folder_name(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  const std::string dir = path.substr(0, slash);
  const std::size_t s2 = dir.find_last_of('/');
  return s2 == std::string::npos ? dir : dir.substr(s2 + 1);
}

// The model with every length multiplied by s (axes unchanged).
kinematics::Model scaled(const kinematics::Model& m, double s) {
  std::vector<kinematics::Joint> joints = m.joints();
  std::vector<kinematics::Frame> frames = m.frames();
  for (auto& j : joints) j.anchor *= s;
  for (auto& f : frames) f.pose.p *= s;
  return kinematics::Model(std::move(joints), std::move(frames));
}

Design from_robot(const std::string& file, std::string curation_file) {
  if (curation_file.empty()) curation_file = std::string(LEGO_SOURCE_DIR) + "/data/curation/" + folder_name(file) + ".xml";
  const design::Curation c = design::load_curation(curation_file);
  const design::CuratedRobot r = design::resolve(c, io::load_robot(file));
  const design::ScrewFeatures f = design::encode_screw(r);
  const design::DecodedDesign d = design::decode_screw(design::half_vector(f));
  return {c.robot, scaled(d.model, f.scale), d.n_tot, f.scale};
}

Design from_dataset_row(const std::string& id) {
  const pipeline::CsvTable t = pipeline::load_csv_table(std::string(LEGO_SOURCE_DIR) + "/data/robots_screw.csv");
  for (std::size_t r = 0; r < t.ids.size(); ++r) {
    if (t.ids[r] != id) continue;
    const design::DecodedDesign d = design::decode_screw(t.values.row(Eigen::Index(r)).transpose());
    return {id, d.model, d.n_tot, 1.0};
  }
  throw Error("data/robots_screw.csv: no row '" + id + "'");
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw Error(path + ": cannot write");
}

// The viewer: one HTML file, the data inlined as JSON, drawn on two canvases.
std::string viewer_html(const std::string& title, double fps, const std::string& human_json, const std::string& robot_json,
                        const std::string& robot_links, const std::string& target_json, const std::string& per_frame_pa) {
  std::string h = R"HTML(<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>retarget: TITLE</title>
<style>body{font-family:sans-serif;margin:12px;background:#fafafa}canvas{background:#fff;border:1px solid #ccc;margin-right:8px}
#bar{margin:8px 0}label{margin-right:12px}</style></head><body>
<h3>TITLE</h3>
<div style="display:flex;flex-wrap:nowrap"><canvas id="human" width="440" height="440"></canvas><canvas id="robot" width="440" height="440"></canvas></div>
<div id="bar"><button id="play">pause</button>
<label>frame <input id="frame" type="range" min="0" value="0" style="width:360px"> <span id="fl"></span></label>
<label>view azimuth <input id="az" type="range" min="-180" max="180" value="25"></label>
<label><input id="tg" type="checkbox" checked> IK targets</label></div>
<div id="info"></div>
<p style="color:#555;font-size:90%">Left: the human (pelvis frame, x forward, y left, z up). Right: the robot (joint anchors as dots, links between
parent and child joints, the JOI ringed; grey crosses: the IK targets). Left arm blue, right arm red. Each panel is scaled to its own figure.</p>
<script>
const FPS=FPSV, H=HUMAN, R=ROBOT, L=LINKS, T=TARGETS, PA=PERFRAME;
const HL=[[0,1],[1,2],[1,5],[2,3],[3,4],[5,6],[6,7]];  // base-neck, neck-shoulders, arms
const HC=['#333','#333','#333','#1f5fbf','#1f5fbf','#c0392b','#c0392b'];
const F=H.length; const slider=document.getElementById('frame'); slider.max=F-1;
let frame=0, playing=true, last=0;
function bounds(seq){let lo=[1e9,1e9,1e9],hi=[-1e9,-1e9,-1e9];for(const fr of seq)for(const p of fr)for(let i=0;i<3;i++){lo[i]=Math.min(lo[i],p[i]);hi[i]=Math.max(hi[i],p[i]);}
 const c=[0,1,2].map(i=>(lo[i]+hi[i])/2);const r=Math.max(1e-6,...[0,1,2].map(i=>hi[i]-lo[i]))*0.62;return {c,r};}
const BH=bounds(H), BR=bounds(R);
function proj(p,b,cv){const az=document.getElementById('az').value*Math.PI/180, el=12*Math.PI/180;
 const x=p[0]-b.c[0],y=p[1]-b.c[1],z=p[2]-b.c[2];
 // camera at azimuth az about z (az = 0: in front, on +x, facing the figure): screen right = (-sin az, cos az, 0),
 // so at az = 0 the figure's left (+y) is on the viewer's right, as when facing a person
 const u=-x*Math.sin(az)+y*Math.cos(az), d=x*Math.cos(az)+y*Math.sin(az);
 const v=z*Math.cos(el)-d*Math.sin(el);
 const s=cv.width/2/b.r;return [cv.width/2+u*s, cv.height/2-v*s];}
function line(ctx,a,b,c,w){ctx.strokeStyle=c;ctx.lineWidth=w;ctx.beginPath();ctx.moveTo(a[0],a[1]);ctx.lineTo(b[0],b[1]);ctx.stroke();}
function dot(ctx,a,r,c,ring){ctx.beginPath();ctx.arc(a[0],a[1],r,0,7);if(ring){ctx.strokeStyle=c;ctx.lineWidth=2;ctx.stroke();}else{ctx.fillStyle=c;ctx.fill();}}
function floor(ctx,b,cv){ctx.strokeStyle='#eee';ctx.lineWidth=1;for(let k=-4;k<=4;k++){const g=b.r*k/4;
 line(ctx,proj([b.c[0]+g,b.c[1]-b.r,b.c[2]-b.r],b,cv),proj([b.c[0]+g,b.c[1]+b.r,b.c[2]-b.r],b,cv),'#eee',1);
 line(ctx,proj([b.c[0]-b.r,b.c[1]+g,b.c[2]-b.r],b,cv),proj([b.c[0]+b.r,b.c[1]+g,b.c[2]-b.r],b,cv),'#eee',1);}
 const o=[b.c[0]-b.r*0.9,b.c[1]+b.r*0.9,b.c[2]-b.r];const a=proj(o,b,cv);
 [[1,0,0,'#e67e22','x'],[0,1,0,'#27ae60','y'],[0,0,1,'#2980b9','z']].forEach(e=>{const q=proj([o[0]+e[0]*b.r*0.25,o[1]+e[1]*b.r*0.25,o[2]+e[2]*b.r*0.25],b,cv);line(ctx,a,q,e[3],2);ctx.fillStyle=e[3];ctx.fillText(e[4],q[0]+3,q[1]);});}
function draw(){const f=frame;
 let cv=document.getElementById('human'),ctx=cv.getContext('2d');ctx.clearRect(0,0,cv.width,cv.height);floor(ctx,BH,cv);
 const hp=H[f].map(p=>proj(p,BH,cv));HL.forEach((e,i)=>line(ctx,hp[e[0]],hp[e[1]],HC[i],4));hp.forEach((p,i)=>dot(ctx,p,i<2?4:5,i<2?'#333':(i<5?'#1f5fbf':'#c0392b')));
 ctx.fillStyle='#000';ctx.fillText('human',10,16);
 cv=document.getElementById('robot');ctx=cv.getContext('2d');ctx.clearRect(0,0,cv.width,cv.height);floor(ctx,BR,cv);
 const rp=R[f].map(p=>proj(p,BR,cv));const n=rp.length;
 L.forEach(e=>line(ctx,rp[e[0]],rp[e[1]],e[2]==1?'#1f5fbf':(e[2]==2?'#c0392b':'#555'),3));
 for(let i=0;i<n-7;i++)dot(ctx,rp[i],3.5,'#222');
 for(let k=0;k<6;k++)dot(ctx,rp[n-6+k],7,k<3?'#1f5fbf':'#c0392b',true);
 dot(ctx,rp[n-7],5,'#000');
 if(document.getElementById('tg').checked)T[f].forEach(p=>{const a=proj(p,BR,cv);line(ctx,[a[0]-4,a[1]-4],[a[0]+4,a[1]+4],'#999',1.5);line(ctx,[a[0]-4,a[1]+4],[a[0]+4,a[1]-4],'#999',1.5);});
 ctx.fillStyle='#000';ctx.fillText('robot',10,16);
 slider.value=f;document.getElementById('fl').textContent=f+' / '+(F-1)+'  ('+(f/FPS).toFixed(2)+' s)';
 document.getElementById('info').textContent='PA-MPJPE of this frame: '+PA[f].toFixed(1)+' mm';}
function tick(t){if(playing&&t-last>=1000/FPS){frame=(frame+1)%F;last=t;draw();}requestAnimationFrame(tick);}
document.getElementById('play').onclick=()=>{playing=!playing;document.getElementById('play').textContent=playing?'pause':'play';};
slider.oninput=()=>{frame=+slider.value;playing=false;document.getElementById('play').textContent='play';draw();};
document.getElementById('az').oninput=draw;document.getElementById('tg').onchange=draw;
// viewer.html#frame=K opens paused at frame K (for screenshots and links).
const m=location.hash.match(/frame=(\d+)/);if(m){frame=Math.min(F-1,+m[1]);playing=false;document.getElementById('play').textContent='play';}
draw();requestAnimationFrame(tick);
</script></body></html>
)HTML";
  auto replace = [&](const std::string& key, const std::string& value) {
    for (std::size_t at = h.find(key); at != std::string::npos; at = h.find(key, at + value.size())) h.replace(at, key.size(), value);
  };
  replace("PERFRAME", per_frame_pa);
  replace("TARGETS", target_json);
  replace("HUMAN", human_json);
  replace("ROBOT", robot_json);
  replace("LINKS", robot_links);
  replace("FPSV", number(fps));
  replace("TITLE", title);
  return h;
}

std::string point_json(const Eigen::Vector3d& p) {
  return "[" + number(p.x()) + "," + number(p.y()) + "," + number(p.z()) + "]";
}

int fail(const std::string& message) {
  std::fprintf(stderr, "retarget_motion: %s\n%s", message.c_str(), kUsage);
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::string robot_file, row, motion_file, out_dir, curation_file;
  bool humanoid = false;
  double fps = 0, scale_override = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw Error(std::string(a) + " needs a value");
      return argv[++i];
    };
    try {
      if (a == "--robot") robot_file = value();
      else if (a == "--dataset-row") row = value();
      else if (a == "--humanoid") humanoid = true;
      else if (a == "--motion") motion_file = value();
      else if (a == "--out") out_dir = value();
      else if (a == "--curation") curation_file = value();
      else if (a == "--fps" || a == "--scale") {
        const std::string v = value();
        double x = 0;
        if (const char* why = lego::parse_finite_double(v, x)) return fail(std::string(a) + " '" + v + "': " + why);
        if (!(x > 0)) return fail(std::string(a) + " must be positive");
        (a == "--fps" ? fps : scale_override) = x;
      } else if (a == "-h" || a == "--help") {
        std::fputs(kUsage, stdout);
        return 0;
      } else {
        return fail("unknown argument '" + std::string(a) + "'");
      }
    } catch (const Error& e) {
      return fail(e.what());
    }
  }
  if (int(!robot_file.empty()) + int(!row.empty()) + int(humanoid) != 1) return fail("give exactly one of --robot, --dataset-row, --humanoid");
  if (motion_file.empty() || out_dir.empty()) return fail("--motion and --out are required");

  try {
    Design design;
    if (humanoid) design = {"humanoid (test robot)", testing::humanoid_upper_body(), 20, 1.0};
    else if (!robot_file.empty()) design = from_robot(robot_file, curation_file);
    else design = from_dataset_row(row);
    if (scale_override > 0) {  // the decoded model is in normalised units (shoulder-to-base = 1)
      design.model = scaled(design.model, scale_override / design.scale);
      design.scale = scale_override;
    }
    const kinematics::Model& model = design.model;

    retarget::HumanOptions ho;
    ho.fps = fps;
    const retarget::HumanMotion human = retarget::load_human_motion(motion_file, ho);
    pipeline::ObjectiveWorkspace ws;
    const pipeline::ObjectiveValue J = pipeline::objective(model, design.n_tot, human, ws);
    if (!J.ok()) throw Error("the design could not be scored: " + J.failure);
    const retarget::RetargetResult& r = ws.results[0];
    const int F = human.num_frames(), n = model.num_joints();
    Eigen::VectorXd per_frame;
    metrics::pose_errors_mm(r.joi, human.joi, retarget::num_joi, &per_frame);
    // MPJPE: meaningful in metres only when the model is (a curated robot, or a row given --scale).
    const double mpjpe = J.motions[0].mpjpe_mm;

    // joints.csv
    std::string csv = "frame,time";
    for (const auto& j : model.joints()) csv += "," + j.name;
    csv += "\n";
    for (int f = 0; f < F; ++f) {
      csv += std::to_string(f) + "," + number(f * human.frame_time);
      for (int j = 0; j < n; ++j) csv += "," + number(r.joints(j, f));
      csv += "\n";
    }
    write_file(out_dir + "/joints.csv", csv);

    // JOI trajectories (metres): base, neck, then design::joi_frames.
    const char* names[] = {"base", "neck", "l_shoulder", "l_elbow", "l_wrist", "r_shoulder", "r_elbow", "r_wrist"};
    std::string hcsv = "frame,joint,x,y,z\n", rcsv = "frame,joint,x,y,z,target_x,target_y,target_z\n";
    std::string hjs = "[", rjs = "[", tjs = "[", pjs = "[";
    kinematics::Data data(model);
    for (int f = 0; f < F; ++f) {
      std::vector<Eigen::Vector3d> hp = {Eigen::Vector3d::Zero(), human.neck.col(f)};
      std::vector<Eigen::Vector3d> rp = {Eigen::Vector3d::Zero(), (r.joi.col(6 * f) + r.joi.col(6 * f + 3)) / 2};
      std::vector<Eigen::Vector3d> tp = {Eigen::Vector3d::Zero(), (r.targets.col(6 * f) + r.targets.col(6 * f + 3)) / 2};
      for (int k = 0; k < 6; ++k) {
        hp.push_back(human.joi.col(6 * f + k));
        rp.push_back(r.joi.col(6 * f + k));
        tp.push_back(r.targets.col(6 * f + k));
      }
      for (int k = 0; k < 8; ++k) {
        hcsv += std::to_string(f) + "," + names[k] + "," + number(hp[k].x()) + "," + number(hp[k].y()) + "," + number(hp[k].z()) + "\n";
        rcsv += std::to_string(f) + "," + names[k] + "," + number(rp[k].x()) + "," + number(rp[k].y()) + "," + number(rp[k].z());
        rcsv += k < 2 ? std::string(",,,") : "," + number(tp[k].x()) + "," + number(tp[k].y()) + "," + number(tp[k].z());
        rcsv += "\n";
      }
      // Viewer: human points; robot joint anchors, then the base, then the 6 JOI.
      hjs += (f ? ",[" : "[");
      for (int k = 0; k < 8; ++k) hjs += (k ? "," : "") + point_json(hp[k]);
      hjs += "]";
      kinematics::fk(model, data, r.joints.col(f));
      rjs += (f ? ",[" : "[");
      for (int j = 0; j < n; ++j) rjs += point_json(data.anchor.col(j)) + ",";
      rjs += point_json(Eigen::Vector3d::Zero());
      for (int k = 0; k < 6; ++k) rjs += "," + point_json(rp[2 + k]);
      rjs += "]";
      tjs += (f ? ",[" : "[");
      for (int k = 0; k < 6; ++k) tjs += (k ? "," : "") + point_json(tp[2 + k]);
      tjs += "]";
      pjs += (f ? "," : "") + number(per_frame[f]);
    }
    hjs += "]", rjs += "]", tjs += "]", pjs += "]";
    write_file(out_dir + "/joi_human.csv", hcsv);
    write_file(out_dir + "/joi_robot.csv", rcsv);

    // Robot links: parent anchor → child anchor (base = index n), carrier → JOI. Colour by side.
    auto side_of = [&](const std::string& name) { return name.rfind("l_", 0) == 0 ? 1 : name.rfind("r_", 0) == 0 ? 2 : 0; };
    std::string links = "[";
    bool first = true;
    for (int j = 0; j < n; ++j) {
      const int p = model.joint(j).parent < 0 ? n : model.joint(j).parent;
      links += std::string(first ? "" : ",") + "[" + std::to_string(p) + "," + std::to_string(j) + "," + std::to_string(side_of(model.joint(j).name)) + "]";
      first = false;
    }
    const auto frames = retarget::find_joi_frames(model);
    for (int k = 0; k < 6; ++k) {
      const int c = model.frame(frames[k]).joint;
      links += std::string(first ? "" : ",") + "[" + std::to_string(c < 0 ? n : c) + "," + std::to_string(n + 1 + k) + "," + std::to_string(k < 3 ? 1 : 2) + "]";
      first = false;
    }
    links += "]";
    const double out_fps = 1 / human.frame_time;
    write_file(out_dir + "/viewer.html",
               viewer_html(design.name + " ← " + motion_file.substr(motion_file.find_last_of('/') + 1) +
                               " (PA-MPJPE " + number(J.motions[0].pa_mpjpe_mm) + " mm, N_tot " + std::to_string(design.n_tot) + ")",
                           out_fps, hjs, rjs, links, tjs, pjs));

    const auto& ik = r.ik;
    std::string m;
    m += "design=" + design.name + "\nmotion=" + motion_file + "\n";
    m += "pa_mpjpe_mm=" + number(J.motions[0].pa_mpjpe_mm) + "\nmpjpe_mm=" + number(mpjpe) + "\n";
    m += "n_tot=" + std::to_string(design.n_tot) + "\nobjective=" + number(J.value) + "\nframes=" + std::to_string(F) + "\n";
    m += "fps=" + number(out_fps) + "\ntpose_dropped=" + std::to_string(int(human.tpose_dropped)) + "\n";
    m += "model_scale_m=" + number(design.scale) + "\n";
    // A dataset row without --scale stays in normalised units: its MPJPE is not in mm (PA-MPJPE is).
    m += std::string("mpjpe_in_mm=") + (row.empty() || scale_override > 0 ? "1" : "0 (normalised design; give --scale)") + "\n";
    m += "ik_converged=" + std::to_string(ik.count(kinematics::IkStatus::converged)) + "\n";
    m += "ik_max_iterations=" + std::to_string(ik.count(kinematics::IkStatus::max_iterations)) + "\n";
    m += "ik_stalled_at_limits=" + std::to_string(ik.count(kinematics::IkStatus::stalled_at_limits)) + "\n";
    m += "ik_unreachable=" + std::to_string(ik.count(kinematics::IkStatus::unreachable)) + "\n";
    m += "ik_iterations_per_frame=" + number(double(ik.iterations) / F) + "\n";
    if (row.empty() || scale_override > 0)
      m += "ik_mean_max_target_error_mm=" + number(ik.mean_error * 1000) + "\n";
    else
      m += "ik_mean_max_target_error_normalised=" + number(ik.mean_error) + "\n";
    write_file(out_dir + "/metrics.txt", m);
    std::fputs(m.c_str(), stdout);
    std::printf("PA-MPJPE_mm=%s MPJPE_mm=%s N_tot=%d frames=%d\n", number(J.motions[0].pa_mpjpe_mm).c_str(), number(mpjpe).c_str(),
                design.n_tot, F);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "retarget_motion: %s\n", e.what());
    return 1;
  }
  return 0;
}
