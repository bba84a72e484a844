#pragma once
// A self-contained HTML page that plays a retargeted motion: the human (pelvis frame: base, neck and
// the 6 JOI) and the robot (its joint anchors at every frame, links from each joint to its parent and
// to the JOI it carries, the scaled-direction IK targets it tracks) side by side, with play/pause, a
// frame slider, a view-azimuth slider and each frame's PA-MPJPE. No external script or style: the
// page opens from disk in any browser; `viewer.html#frame=K` opens paused at frame K.
#include <cstdio>
#include <string>

#include <Eigen/Core>

#include "lego/core/error.hpp"
#include "lego/kinematics/data.hpp"
#include "lego/kinematics/fk.hpp"
#include "lego/kinematics/model.hpp"
#include "lego/metrics/mpjpe.hpp"
#include "lego/plot/svg.hpp"
#include "lego/retarget/human.hpp"
#include "lego/retarget/retarget.hpp"

namespace lego::report {

namespace detail {
// A number of the page's data: 6 significant digits.
inline std::string page_number(double v) { return plot::format("%.6g", v); }

template <class S>
std::string json_point(const Vector3<S>& p) {
  return "[" + page_number(double(p.x())) + "," + page_number(double(p.y())) + "," + page_number(double(p.z())) + "]";
}

// The side of a joint by its name's prefix: 1 left ("l_"), 2 right ("r_"), 0 centre.
inline int side_of(const std::string& name) { return name.rfind("l_", 0) == 0 ? 1 : name.rfind("r_", 0) == 0 ? 2 : 0; }

inline const char* viewer_page() {
  return R"HTML(<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>TITLE</title>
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
const m=location.hash.match(/frame=(\d+)/);if(m){frame=Math.min(F-1,+m[1]);playing=false;document.getElementById('play').textContent='play';}
draw();requestAnimationFrame(tick);
</script></body></html>
)HTML";
}
}  // namespace detail

// The viewer page of `result`, the retargeting of `human` onto `model` (retarget::retarget or the
// objective's workspace), titled `title`. Throws InvalidArgument when the result does not fit the
// model or the motion.
template <class S>
std::string viewer_html(const kinematics::ModelTpl<S>& model, const retarget::HumanMotionTpl<S>& human,
                        const retarget::RetargetResultTpl<S>& result, const std::string& title) {
  const int F = human.num_frames(), n = model.num_joints(), J = retarget::num_joi;
  require(result.joints.rows() == n && result.num_frames() == F, "viewer_html: the result was made for another model or motion");
  VectorX<S> per_frame;
  metrics::pose_errors_mm(result.joi, human.joi, J, &per_frame);
  kinematics::DataTpl<S> data(model);
  std::string hjs = "[", rjs = "[", tjs = "[", pjs = "[";
  for (int f = 0; f < F; ++f) {
    const Vector3<S> zero = Vector3<S>::Zero();
    // Human: base, neck, the 6 JOI. Robot: every joint anchor, the base, the 6 JOI it reaches.
    hjs += (f ? ",[" : "[") + detail::json_point(zero) + "," + detail::json_point(Vector3<S>(human.neck.col(f)));
    for (int k = 0; k < J; ++k) hjs += "," + detail::json_point(Vector3<S>(human.joi.col(J * f + k)));
    hjs += "]";
    kinematics::fk(model, data, result.joints.col(f));
    rjs += (f ? ",[" : "[");
    for (int j = 0; j < n; ++j) rjs += detail::json_point(Vector3<S>(data.anchor.col(j))) + ",";
    rjs += detail::json_point(zero);
    for (int k = 0; k < J; ++k) rjs += "," + detail::json_point(Vector3<S>(result.joi.col(J * f + k)));
    rjs += "]";
    tjs += (f ? ",[" : "[");
    for (int k = 0; k < J; ++k) tjs += (k ? "," : "") + detail::json_point(Vector3<S>(result.targets.col(J * f + k)));
    tjs += "]";
    pjs += (f ? "," : "") + detail::page_number(double(per_frame[f]));
  }
  hjs += "]", rjs += "]", tjs += "]", pjs += "]";
  // Links: parent anchor → child anchor (the base is index n), carrier → JOI; coloured by side.
  std::string links = "[";
  for (int j = 0; j < n; ++j) {
    const int p = model.joint(j).parent < 0 ? n : model.joint(j).parent;
    links += std::string(j ? "," : "") + "[" + std::to_string(p) + "," + std::to_string(j) + "," +
             std::to_string(detail::side_of(model.joint(j).name)) + "]";
  }
  const auto frames = retarget::find_joi_frames(model);
  for (int k = 0; k < J; ++k) {
    const int c = model.frame(frames[std::size_t(k)]).joint;
    links += std::string(n + k ? "," : "") + "[" + std::to_string(c < 0 ? n : c) + "," + std::to_string(n + 1 + k) + "," +
             std::to_string(k < 3 ? 1 : 2) + "]";
  }
  links += "]";
  std::string h = detail::viewer_page();
  auto replace = [&](const std::string& key, const std::string& value) {
    for (std::size_t at = h.find(key); at != std::string::npos; at = h.find(key, at + value.size())) h.replace(at, key.size(), value);
  };
  replace("PERFRAME", pjs);
  replace("TARGETS", tjs);
  replace("HUMAN", hjs);
  replace("ROBOT", rjs);
  replace("LINKS", links);
  replace("FPSV", detail::page_number(human.frame_time > S(0) ? double(S(1) / human.frame_time) : 30.0));
  replace("TITLE", plot::escape(title));
  return h;
}

}  // namespace lego::report
