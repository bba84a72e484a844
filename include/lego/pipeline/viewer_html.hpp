#pragma once
// A self-contained HTML page that plays a retargeted motion: the robot's stick figure (its joints at
// every frame, links to their parents, the JOI it reaches) with the scaled-direction targets it
// tracks, in a front view (facing the robot: its left on the right) and a side view, with play/pause and a
// frame slider. No external script or style: the page opens from disk in any browser.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lego/kinematics/data.hpp"
#include "lego/kinematics/fk.hpp"
#include "lego/kinematics/model.hpp"
#include "lego/pipeline/csv_table.hpp"
#include "lego/retarget/retarget.hpp"

namespace lego::pipeline {

namespace detail {
inline std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '&') o += "&amp;";
    else if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}
inline void json_point(std::string& out, const Eigen::Vector3d& p) {
  char b[96];
  std::snprintf(b, sizeof b, "[%.4f,%.4f,%.4f]", p.x(), p.y(), p.z());
  out += b;
}
}  // namespace detail

// The viewer page of `result` (retarget() of some motion onto `model`), titled `title`, played at
// 1 / frame_time frames per second. Throws InvalidArgument when result does not fit the model.
inline std::string viewer_html(const kinematics::Model& model, const retarget::RetargetResult& result,
                               double frame_time, const std::string& title) {
  require(result.joints.rows() == model.num_joints(), "viewer_html: result made for another model");
  const int F = result.num_frames(), n = model.num_joints();
  kinematics::Data data(model);
  std::string parents = "[", frames = "[", targets = "[", carriers = "[";
  for (int j = 0; j < n; ++j) parents += (j ? "," : "") + std::to_string(model.joints()[std::size_t(j)].parent);
  for (int f = 0; f < model.num_frames(); ++f) carriers += (f ? "," : "") + std::to_string(model.frames()[std::size_t(f)].joint);
  for (int f = 0; f < F; ++f) {
    kinematics::fk(model, data, result.joints.col(f));
    frames += f ? ",[" : "[";
    for (int j = 0; j < n; ++j) {
      if (j) frames += ",";
      detail::json_point(frames, data.anchor.col(j));
    }
    for (int k = 0; k < model.num_frames(); ++k) {
      if (n || k) frames += ",";
      detail::json_point(frames, data.frame_pose[std::size_t(k)].p);
    }
    frames += "]";
    targets += f ? ",[" : "[";
    for (int k = 0; k < retarget::num_joi; ++k) {
      if (k) targets += ",";
      detail::json_point(targets, result.targets.col(Eigen::Index(retarget::num_joi) * f + k));
    }
    targets += "]";
  }
  parents += "]", frames += "]", targets += "]", carriers += "]";
  std::string h = R"(<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>TITLE</title>
<style>body{font:14px sans-serif;margin:12px}canvas{border:1px solid #ccc;margin-right:8px}</style></head>
<body><h3>TITLE</h3>
<canvas id="front" width="420" height="420"></canvas><canvas id="side" width="420" height="420"></canvas><br>
<button id="play">pause</button> <input id="slider" type="range" min="0" max="LAST" value="0" style="width:600px"> <span id="lbl"></span>
<p>Grey: links of the design; blue dots: joints; red: the JOI it reaches; green rings: the IK targets
(scaled-direction targets from the human). Left: front view (robot's left on the right); right: side view (forward to the right).</p>
<script>
const P=PARENTS, C=CARRIERS, X=FRAMES, T=TARGETS, N=P.length, dt=DT;
let all=[];X.forEach(f=>f.forEach(p=>all.push(p)));T.forEach(f=>f.forEach(p=>all.push(p)));all.push([0,0,0]);
let r=1e-9;all.forEach(p=>r=Math.max(r,Math.abs(p[0]),Math.abs(p[1]),Math.abs(p[2])));
function draw(id,f,h){const c=document.getElementById(id),g=c.getContext('2d');g.clearRect(0,0,c.width,c.height);
 const s=c.width/(2.2*r),px=p=>[c.width/2+s*p[h],c.height/2-s*p[2]];const pts=X[f];
 g.strokeStyle='#888';g.lineWidth=3;const seg=(a,b)=>{const A=px(a),B=px(b);g.beginPath();g.moveTo(A[0],A[1]);g.lineTo(B[0],B[1]);g.stroke();};
 for(let j=0;j<N;j++)seg(P[j]<0?[0,0,0]:pts[P[j]],pts[j]);
 for(let k=0;k<C.length;k++)seg(C[k]<0?[0,0,0]:pts[C[k]],pts[N+k]);
 g.fillStyle='#36c';for(let j=0;j<N;j++){const A=px(pts[j]);g.beginPath();g.arc(A[0],A[1],3,0,7);g.fill();}
 g.fillStyle='#d33';for(let k=0;k<C.length;k++){const A=px(pts[N+k]);g.beginPath();g.arc(A[0],A[1],5,0,7);g.fill();}
 g.strokeStyle='#2a2';g.lineWidth=2;T[f].forEach(p=>{const A=px(p);g.beginPath();g.arc(A[0],A[1],7,0,7);g.stroke();});}
let f=0,playing=true;const sl=document.getElementById('slider'),lb=document.getElementById('lbl');
function show(){draw('front',f,1);draw('side',f,0);sl.value=f;lb.textContent='frame '+f+' / '+(X.length-1);}
sl.oninput=()=>{f=+sl.value;show();};
document.getElementById('play').onclick=e=>{playing=!playing;e.target.textContent=playing?'pause':'play';};
const m=location.hash.match(/frame=(\d+)/);if(m){f=Math.min(+m[1],X.length-1);playing=false;}
show();setInterval(()=>{if(playing){f=(f+1)%X.length;show();}},1000*dt);
</script></body></html>
)";
  auto replace = [&](const std::string& key, const std::string& value) {
    for (std::size_t p = h.find(key); p != std::string::npos; p = h.find(key, p + value.size())) h.replace(p, key.size(), value);
  };
  replace("TITLE", detail::xml_escape(title));
  replace("LAST", std::to_string(std::max(0, F - 1)));
  replace("PARENTS", parents);
  replace("CARRIERS", carriers);
  replace("FRAMES", frames);
  replace("TARGETS", targets);
  replace("DT", format_number(frame_time > 0 ? frame_time : 1.0 / 30));
  return h;
}

}  // namespace lego::pipeline
