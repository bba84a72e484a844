#pragma once
// A self-contained HTML page that plays a retargeted motion in 3-D: the human (pelvis frame: base,
// neck and the 6 JOI) and the robot (its links as capsules between joint anchors and to the JOI they
// carry, joints as spheres, the JOI ringed, optionally the scaled-direction IK targets) side by side
// under one camera, or overlaid. Canvas 2D with a perspective camera (drag: orbit, wheel: zoom,
// double-click: home), a ground grid, axes and shadows; play/pause/scrub (slider, space, arrows),
// speed, each frame's PA-MPJPE and a sparkline of it, the self-collision frames (when given) in red.
// No external script or style: the page opens from disk in any browser; `viewer.html#frame=K` opens
// paused at frame K (`#frame=K&overlay`: overlaid). After its first draw the page sets
// `document.body.dataset.viewer = "ok"`, on any script error "error: <message>", so a headless
// browser can tell a working page from a broken one (tests/viewer_in_browser.py).
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lego/core/error.hpp"
#include "lego/kinematics/data.hpp"
#include "lego/kinematics/fk.hpp"
#include "lego/kinematics/model.hpp"
#include "lego/metrics/mpjpe.hpp"
#include "lego/plot/svg.hpp"
#include "lego/report/design_mjcf.hpp"
#include "lego/retarget/human.hpp"
#include "lego/retarget/retarget.hpp"

namespace lego::report {

// What the viewer shows beyond the motion itself.
struct ViewerOptions {
  // Per frame, nonzero where the design self-collides: red on the timeline and "self-collision" in
  // the info line. Empty (the default: the frames the result's clearance puts below 0, when it was
  // retargeted with link volumes) or one entry per motion frame.
  std::vector<char> collision_frames;
  // The link volumes drawn (design/link_volumes.hpp): as thick as the robot files' collision capsules.
  design::LinkVolumeOptions volumes;
};

namespace detail {
// A number of the page's data: 6 significant digits.
inline std::string page_number(double v) { return plot::format("%.6g", v); }

// Appends "x,y,z" of p (no brackets: a frame is one flat list, which keeps the page ~7 % smaller).
template <class S>
void append_xyz(std::string& out, const Vector3<S>& p, bool first) {
  if (!first) out += ',';
  out += page_number(double(p.x())) + "," + page_number(double(p.y())) + "," + page_number(double(p.z()));
}

// The side of a joint by its name's prefix: 1 left ("l_"), 2 right ("r_"), 0 centre.
inline int side_of(const std::string& name) { return name.rfind("l_", 0) == 0 ? 1 : name.rfind("r_", 0) == 0 ? 2 : 0; }

// The page up to the data script; TITLE is replaced by the escaped title. The first script comes
// before everything else so that an error anywhere later (even a syntax error) is reported.
inline const char* viewer_head() {
  return R"HTML(<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>TITLE</title>
<script>
function viewerFailed(m){const b=document.body||document.documentElement;b.dataset.viewer='error: '+m;
 const s=document.getElementById('status');if(s){s.textContent='viewer error: '+m;s.style.display='block';}}
window.onerror=(m,src,line)=>{viewerFailed(String(m)+(line?' (line '+line+')':''));};
window.addEventListener('unhandledrejection',e=>viewerFailed(String(e.reason&&e.reason.message||e.reason)));
</script>
<style>body{font-family:sans-serif;margin:12px;background:#fafafa;color:#222}canvas{display:block}
#view{border:1px solid #ccc;cursor:grab;touch-action:none}#bar,#scrub,#info{margin:6px 0}#bar>*{margin-right:10px}
#frame{width:720px;margin:0;display:block}#timeline{border:1px solid #ddd;cursor:pointer}
#status{display:none;color:#fff;background:#c0392b;padding:6px;margin:6px 0}#col{color:#c0392b;font-weight:bold}</style></head><body>
<h3>TITLE</h3>
<div id="status"></div>
<canvas id="view"></canvas>
<div id="bar"><button id="play">pause</button>
<label>speed <select id="speed"><option>0.1</option><option>0.25</option><option>0.5</option><option selected>1</option>
<option>2</option><option>4</option></select>&times;</label>
<label><input id="overlay" type="checkbox"> overlay</label>
<label><input id="tg" type="checkbox" checked> IK targets</label>
<button id="home">reset view</button></div>
<div id="scrub"><input id="frame" type="range" min="0" value="0"><canvas id="timeline"></canvas></div>
<div id="info"><span id="fl"></span> &middot; <span id="pa"></span> <span id="col"></span></div>
<p style="color:#555;font-size:90%;max-width:960px">Drag a panel to orbit, wheel to zoom, double-click to reset; space plays or pauses,
&larr; &rarr; step one frame. Left: the human (pelvis frame, x forward, y left, z up; the ground grid sits under the lowest point).
Right, or overlaid: the robot (links as capsules, joints as spheres, the JOI ringed; grey crosses: the IK targets), scaled to the
human's base-to-neck distance. Left arm blue, right arm red; axes x orange, y green, z purple. Under the slider: each frame's
PA-MPJPE, self-collision frames in red.</p>
<script>'use strict';
)HTML";
}

// The page after the data script: reads FPS, H, R, L, T, PA, C, RS, RR, NJ (viewer_html writes them).
inline const char* viewer_script() {
  return R"HTML(const F=H.length, BG=[248,249,251], GREY=[85,85,85], DARK=[58,62,70], SIDE=[GREY,[31,95,191],[192,57,43]];
if(F<1||R.length!==F||T.length!==F||PA.length!==F||H[0].length!==21||R[0].length!==3*(NJ+6))
 throw new Error('page data: inconsistent sizes');
// Every frame as 3-D points in the human's metres. Human: base (origin), neck, 6 JOI. Robot, scaled
// by RS: the NJ joint anchors, base (origin, index NJ), 6 JOI; its IK targets.
const tri=(a,s)=>{const o=[];for(let i=0;i<a.length;i+=3)o.push([a[i]*s,a[i+1]*s,a[i+2]*s]);return o;};
const HP=H.map(a=>[[0,0,0]].concat(tri(a,1))), RP=R.map(a=>{const p=tri(a,RS);p.splice(NJ,0,[0,0,0]);return p;}), TP=T.map(a=>tri(a,RS));
const HL=[[0,1,0],[1,2,0],[1,5,0],[2,3,1],[3,4,1],[5,6,2],[6,7,2]];  // human links [from, to, side]
const HR=0.025, RC=RR*RS;  // capsule radii (m): the human's limbs, the robot's links as drawn
const COLL=new Uint8Array(F);C.forEach(f=>COLL[f]=1);
const MEAN=PA.reduce((a,b)=>a+b,0)/F;
// The camera looks at the centre of everything drawn over the whole motion, so it never jumps.
const lo=[1/0,1/0,1/0],hi=[-1/0,-1/0,-1/0];
for(const fr of HP.concat(RP))for(const p of fr)for(let i=0;i<3;i++){lo[i]=Math.min(lo[i],p[i]);hi[i]=Math.max(hi[i],p[i]);}
const CTR=[0,1,2].map(i=>(lo[i]+hi[i])/2), RAD=Math.max(1e-3,Math.hypot(hi[0]-lo[0],hi[1]-lo[1],hi[2]-lo[2])/2), FLOOR=lo[2]-HR;
// Home zoom 1.3: the bounding sphere of the whole motion is wider than the figure of any one frame.
const FOV=35*Math.PI/180, HOME={az:25,el:15,zoom:1.3};
let cam=Object.assign({},HOME), frame=0, playing=true, acc=0, lastT=null, dirty=false, drawn=false;
const $=id=>document.getElementById(id);
function hidpi(cv,w,h){const d=window.devicePixelRatio||1;cv.width=Math.round(w*d);cv.height=Math.round(h*d);
 cv.style.width=w+'px';cv.style.height=h+'px';const c=cv.getContext('2d');c.setTransform(d,0,0,d,0,0);return c;}
const VW=960, VH=520, TW=720, TH=40, ctx=hidpi($('view'),VW,VH), tctx=hidpi($('timeline'),TW,TH);
// Perspective camera on a sphere around CTR: azimuth about z (0: on +x, facing the figure, whose left
// is then on the viewer's right), elevation above the ground; zoom moves it closer.
function camera(vp){const a=cam.az*Math.PI/180,e=cam.el*Math.PI/180,ca=Math.cos(a),sa=Math.sin(a),ce=Math.cos(e),se=Math.sin(e);
 const D=RAD/Math.sin(FOV/2)/cam.zoom, bk=[ce*ca,ce*sa,se], rt=[-sa,ca,0], up=[-se*ca,-se*sa,ce];
 const eye=[CTR[0]+D*bk[0],CTR[1]+D*bk[1],CTR[2]+D*bk[2]], f=Math.min(vp.w,vp.h)/2/Math.tan(FOV/2);
 return {D,f,near:0.05*RAD,
  cam(p){const x=p[0]-eye[0],y=p[1]-eye[1],z=p[2]-eye[2];return [x*rt[0]+y*rt[1],x*up[0]+y*up[1]+z*up[2],-(x*bk[0]+y*bk[1]+z*bk[2])];},
  screen(c){return [vp.x+vp.w/2+f*c[0]/c[2],vp.y+vp.h/2-f*c[1]/c[2],c[2]];},
  proj(p){return this.screen(this.cam(p));},
  far(w){return Math.min(1,Math.max(0,(w-D+RAD)/(2*RAD)));}};}  // 0 nearest .. 1 farthest
// c lightened (k > 0) or darkened (k < 0), then faded into the background with depth (aerial perspective).
function shade(c,t,k){return 'rgb('+c.map((v,i)=>{let x=k>=0?v+(255-v)*k:v*(1+k);return Math.round(x+(BG[i]-x)*0.45*t);}).join(',')+')';}
function seg(a,b){ctx.beginPath();ctx.moveTo(a[0],a[1]);ctx.lineTo(b[0],b[1]);ctx.stroke();}
function disc(p,r){ctx.beginPath();ctx.arc(p[0],p[1],r,0,2*Math.PI);ctx.fill();}
// A line of the scene, clipped at the near plane (the grid reaches behind a close camera).
function line3(cm,a,b){let A=cm.cam(a),B=cm.cam(b);const n=cm.near;if(A[2]<n&&B[2]<n)return;
 if(A[2]<n||B[2]<n){const s=(n-A[2])/(B[2]-A[2]),M=[A[0]+s*(B[0]-A[0]),A[1]+s*(B[1]-A[1]),n];if(A[2]<n)A=M;else B=M;}
 seg(cm.screen(A),cm.screen(B));}
// Scene items carry their depth; drawn far to near (painter's algorithm).
function capsule(P,cm,a,b,r,col,alpha){const A=cm.proj(a),B=cm.proj(b);if(A[2]<cm.near||B[2]<cm.near)return;
 const w=(A[2]+B[2])/2,rs=Math.max(1,cm.f*r/w);
 P.push({w,draw(){const t=cm.far(w);ctx.globalAlpha=alpha;ctx.lineCap='round';
  // A zero-length segment strokes nothing, so a link between coincident joints is a disc.
  if(Math.hypot(B[0]-A[0],B[1]-A[1])<0.5){ctx.fillStyle=shade(col,t,0);disc(A,rs);return;}
  ctx.strokeStyle=shade(col,t,-0.1);ctx.lineWidth=2*rs;seg(A,B);
  const o=-0.3*rs;ctx.strokeStyle=shade(col,t,0.4);ctx.lineWidth=0.7*rs;seg([A[0]+o,A[1]+o],[B[0]+o,B[1]+o]);}});}
function sphere(P,cm,p,r,col,alpha,ring){const S=cm.proj(p);if(S[2]<cm.near)return;const rs=Math.max(1.5,cm.f*r/S[2]);
 P.push({w:S[2]-r,draw(){const t=cm.far(S[2]);ctx.globalAlpha=alpha;
  const g=ctx.createRadialGradient(S[0]-0.35*rs,S[1]-0.35*rs,0.1*rs,S[0],S[1],rs);
  g.addColorStop(0,shade(col,t,0.55));g.addColorStop(1,shade(col,t,-0.25));ctx.fillStyle=g;disc(S,rs);
  if(ring){ctx.strokeStyle=shade(col,t,0);ctx.lineWidth=2;ctx.beginPath();ctx.arc(S[0],S[1],rs+4,0,2*Math.PI);ctx.stroke();}}});}
function cross(P,cm,p){const S=cm.proj(p);if(S[2]<cm.near)return;
 P.push({w:S[2],draw(){ctx.globalAlpha=1;ctx.strokeStyle='#8a8a8a';ctx.lineWidth=1.5;
  seg([S[0]-4,S[1]-4],[S[0]+4,S[1]+4]);seg([S[0]-4,S[1]+4],[S[0]+4,S[1]-4]);}});}
// The base frame's axes; z is purple because blue and red are the arms.
function axes(P,cm){const o=cm.proj([0,0,0]);if(o[2]<cm.near)return;
 [[1,0,0,'#e67e22','x'],[0,1,0,'#27ae60','y'],[0,0,1,'#8e44ad','z']].forEach(e=>{
  const q=cm.proj([e[0]*RAD*0.3,e[1]*RAD*0.3,e[2]*RAD*0.3]);if(q[2]<cm.near)return;
  P.push({w:(o[2]+q[2])/2,draw(){ctx.globalAlpha=1;ctx.lineCap='butt';ctx.strokeStyle=e[3];ctx.lineWidth=2;seg(o,q);
   ctx.font='12px sans-serif';ctx.fillStyle=e[3];ctx.fillText(e[4],q[0]+3,q[1]-3);}});});}
function step(x){const p=Math.pow(10,Math.floor(Math.log10(x))),m=x/p;return p*(m<2?1:m<5?2:5);}
function ground(cm){const s=step(RAD/3),n=Math.ceil(1.4*RAD/s),cx=Math.round(CTR[0]/s)*s,cy=Math.round(CTR[1]/s)*s;
 ctx.globalAlpha=1;ctx.lineCap='butt';ctx.strokeStyle='#dde1e6';ctx.lineWidth=1;
 for(let k=-n;k<=n;k++){line3(cm,[cx+k*s,cy-n*s,FLOOR],[cx+k*s,cy+n*s,FLOOR]);line3(cm,[cx-n*s,cy+k*s,FLOOR],[cx+n*s,cy+k*s,FLOOR]);}
 return s;}
function shadow(cm,a,b,r){const A=cm.proj([a[0],a[1],FLOOR]),B=cm.proj([b[0],b[1],FLOOR]);if(A[2]<cm.near||B[2]<cm.near)return;
 ctx.lineWidth=Math.max(1,2*cm.f*r/((A[2]+B[2])/2));seg(A,B);}
// One figure of frame f into the item list P (and its shadow straight onto the ground).
function human(P,cm,f,alpha){const p=HP[f];
 ctx.globalAlpha=alpha;ctx.lineCap='round';ctx.strokeStyle='rgba(40,50,60,0.08)';HL.forEach(e=>shadow(cm,p[e[0]],p[e[1]],HR));
 HL.forEach(e=>capsule(P,cm,p[e[0]],p[e[1]],HR,SIDE[e[2]],alpha));
 p.forEach((q,i)=>sphere(P,cm,q,1.3*HR,i<2?GREY:SIDE[i<5?1:2],alpha,false));}
function robot(P,cm,f){const p=RP[f];
 ctx.globalAlpha=1;ctx.lineCap='round';ctx.strokeStyle='rgba(40,50,60,0.10)';L.forEach(e=>shadow(cm,p[e[0]],p[e[1]],RC));
 L.forEach(e=>capsule(P,cm,p[e[0]],p[e[1]],RC,SIDE[e[2]],1));
  // Joint balls 1.5 times the capsule radius, as design_mjcf's spheres.
 for(let i=0;i<NJ;i++)sphere(P,cm,p[i],1.5*RC,DARK,1,false);
 sphere(P,cm,p[NJ],2*RC,[20,20,20],1,false);
 for(let k=0;k<6;k++)sphere(P,cm,p[NJ+1+k],1.5*RC,SIDE[k<3?1:2],1,true);
 if($('tg').checked)TP[f].forEach(q=>cross(P,cm,q));}
function panel(vp,label,fill){ctx.save();ctx.beginPath();ctx.rect(vp.x,vp.y,vp.w,vp.h);ctx.clip();
 const cm=camera(vp),P=[],s=ground(cm);axes(P,cm);fill(P,cm);
 P.sort((a,b)=>b.w-a.w);P.forEach(it=>it.draw());
 ctx.globalAlpha=1;ctx.fillStyle='#222';ctx.font='13px sans-serif';ctx.fillText(label,vp.x+10,vp.y+18);
 ctx.fillStyle='#888';ctx.font='11px sans-serif';ctx.fillText('grid '+s.toPrecision(2)+' m',vp.x+10,vp.y+vp.h-10);ctx.restore();}
const RLABEL='robot (scaled \u00d7'+RS.toPrecision(3)+' to the human\u2019s base-to-neck)';
function draw(){const f=frame;ctx.globalAlpha=1;ctx.fillStyle='rgb('+BG+')';ctx.fillRect(0,0,VW,VH);ctx.font='12px sans-serif';
 if($('overlay').checked)panel({x:0,y:0,w:VW,h:VH},'human (translucent) and '+RLABEL,(P,cm)=>{human(P,cm,f,0.35);robot(P,cm,f);});
 else{panel({x:0,y:0,w:VW/2,h:VH},'human',(P,cm)=>human(P,cm,f,1));panel({x:VW/2,y:0,w:VW/2,h:VH},RLABEL,(P,cm)=>robot(P,cm,f));
  ctx.globalAlpha=1;ctx.strokeStyle='#ccc';ctx.lineWidth=1;seg([VW/2,0],[VW/2,VH]);}
 timeline();$('frame').value=f;$('fl').textContent='frame '+f+' / '+(F-1)+' ('+(f/FPS).toFixed(2)+' s)';
 $('pa').textContent='PA-MPJPE of this frame: '+PA[f].toFixed(1)+' mm (motion mean '+MEAN.toFixed(1)+' mm)';
 $('col').textContent=COLL[f]?'self-collision':'';
 const b=document.body.dataset;b.frame=f;
 if(!drawn){drawn=true;const r=$('view').getBoundingClientRect();
  b.canvas=[r.left+window.scrollX,r.top+window.scrollY,r.width,r.height].map(Math.round).join(',');  // where a screenshot finds the view
  if(!b.viewer)b.viewer='ok';}}
// The timeline under the slider: collision frames as red bands, the per-frame PA-MPJPE as a
// sparkline from the motion's least to largest error, so small changes show (both drawn once), the
// current frame as a marker.
const PMIN=PA.reduce((a,b)=>Math.min(a,b)), PMAX=PA.reduce((a,b)=>Math.max(a,b));
const tx=f=>(f+0.5)/F*TW, ty=v=>TH-4-(TH-10)*(v-PMIN)/Math.max(1e-9,PMAX-PMIN);
const spark=document.createElement('canvas');{const c=hidpi(spark,TW,TH);c.fillStyle='#fff';c.fillRect(0,0,TW,TH);
 c.fillStyle='rgba(192,57,43,0.35)';C.forEach(f=>c.fillRect(tx(f)-Math.max(0.5,TW/F/2),0,Math.max(1,TW/F),TH));
 c.fillStyle='#c0392b';C.forEach(f=>c.fillRect(tx(f)-Math.max(0.5,TW/F/2),0,Math.max(1,TW/F),4));
 c.strokeStyle='#34495e';c.lineWidth=1.2;c.beginPath();PA.forEach((v,f)=>f?c.lineTo(tx(f),ty(v)):c.moveTo(tx(f),ty(v)));c.stroke();
 const lab='PA-MPJPE '+PMIN.toFixed(1)+'\u2013'+PMAX.toFixed(1)+' mm';c.font='10px sans-serif';
 c.fillStyle='rgba(255,255,255,0.8)';c.fillRect(2,TH-14,c.measureText(lab).width+4,12);c.fillStyle='#666';c.fillText(lab,4,TH-4);}
function timeline(){tctx.drawImage(spark,0,0,TW,TH);const x=tx(frame);tctx.strokeStyle='#000';tctx.lineWidth=1;
 tctx.beginPath();tctx.moveTo(x,0);tctx.lineTo(x,TH);tctx.stroke();
 tctx.fillStyle='#000';tctx.beginPath();tctx.arc(x,ty(PA[frame]),2.5,0,7);tctx.fill();}
function setPlaying(p){playing=p;$('play').textContent=p?'pause':'play';lastT=null;acc=0;}
function seek(f){setPlaying(false);frame=(Math.round(f)%F+F)%F;draw();}
function tick(t){if(playing){if(lastT!==null){const dt=Math.min(250,t-lastT);acc+=dt/1000*FPS*(+$('speed').value);
  const k=Math.floor(acc);if(k>0){acc-=k;frame=(frame+k)%F;dirty=true;}}lastT=t;}
 if(dirty){dirty=false;draw();}requestAnimationFrame(tick);}
$('play').onclick=()=>{setPlaying(!playing);$('play').blur();};
$('frame').max=F-1;$('frame').oninput=()=>seek(+$('frame').value);
['overlay','tg','speed'].forEach(id=>$(id).onchange=()=>{$(id).blur();draw();});
$('home').onclick=()=>{cam=Object.assign({},HOME);draw();$('home').blur();};
const view=$('view');let drag=null;
// Capturing keeps a drag alive outside the canvas; a browser that refuses it only loses that.
const capture=(el,e)=>{try{el.setPointerCapture(e.pointerId);}catch(_){}};
view.addEventListener('pointerdown',e=>{drag=[e.clientX,e.clientY];capture(view,e);view.style.cursor='grabbing';});
view.addEventListener('pointermove',e=>{if(!drag)return;cam.az-=0.4*(e.clientX-drag[0]);
 cam.el=Math.max(-80,Math.min(89,cam.el+0.4*(e.clientY-drag[1])));drag=[e.clientX,e.clientY];dirty=true;});
['pointerup','pointercancel'].forEach(k=>view.addEventListener(k,()=>{drag=null;view.style.cursor='grab';}));
view.addEventListener('wheel',e=>{e.preventDefault();
 cam.zoom=Math.max(0.25,Math.min(4,cam.zoom*Math.exp(-0.0015*e.deltaY)));dirty=true;},{passive:false});
view.addEventListener('dblclick',()=>{cam=Object.assign({},HOME);draw();});
const tl=$('timeline');let scrubbing=false;const tlSeek=e=>seek((e.clientX-tl.getBoundingClientRect().left)/TW*F-0.5);
tl.addEventListener('pointerdown',e=>{scrubbing=true;capture(tl,e);tlSeek(e);});
tl.addEventListener('pointermove',e=>{if(scrubbing)tlSeek(e);});
['pointerup','pointercancel'].forEach(k=>tl.addEventListener(k,()=>{scrubbing=false;}));
// Keys anywhere on the page but in the speed menu (its arrows choose a speed) and browser shortcuts.
document.addEventListener('keydown',e=>{if(e.target.tagName==='SELECT'||e.ctrlKey||e.metaKey||e.altKey)return;
 if(e.key===' '){setPlaying(!playing);e.preventDefault();}
 else if(e.key==='ArrowRight'||e.key==='ArrowLeft'){seek(frame+(e.key==='ArrowRight'?1:-1));e.preventDefault();}
 else if(e.key==='Home'||e.key==='End'){seek(e.key==='Home'?0:F-1);e.preventDefault();}});
function fromHash(){const m=location.hash.match(/frame=(\d+)/);if(m){setPlaying(false);frame=Math.min(F-1,+m[1]);}
 if(/overlay/.test(location.hash))$('overlay').checked=true;}
window.addEventListener('hashchange',()=>{fromHash();draw();});
fromHash();draw();requestAnimationFrame(tick);
</script></body></html>
)HTML";
}
}  // namespace detail

// The viewer page of `result`, the retargeting of `human` onto `model` (retarget::retarget or the
// objective's workspace), titled `title`; `options` marks self-collision frames and sets the capsule
// radius. For the overlay (and the shared camera) the robot is scaled by the ratio of base-to-neck
// distances, the human's mean over frames of |shoulder midpoint| to the model's (base_to_neck_scale):
// the targets chain from that segment, so the scaled robot's neck lands on the human's, and unlike
// PA-MPJPE's per-frame Procrustes scale it stays fixed while the motion plays. Throws
// InvalidArgument when the result does not fit the model or the motion, a number is not finite,
// either figure has its neck at its base, or the options do not fit the motion.
template <class S>
std::string viewer_html(const kinematics::ModelTpl<S>& model, const retarget::HumanMotionTpl<S>& human,
                        const retarget::RetargetResultTpl<S>& result, const std::string& title, const ViewerOptions& options = {}) {
  const int F = human.num_frames(), n = model.num_joints(), J = retarget::num_joi;
  require(F >= 1, "viewer_html: the motion has no frames");
  require(result.joints.rows() == n && result.num_frames() == F, "viewer_html: the result was made for another model or motion");
  require(result.joints.allFinite() && result.targets.allFinite() && human.neck.allFinite(),
          "viewer_html: non-finite joint angles, IK targets or neck positions");
  require(options.collision_frames.empty() || int(options.collision_frames.size()) == F,
          "viewer_html: collision_frames must be empty or have one entry per motion frame");
  VectorX<S> per_frame;
  metrics::pose_errors_mm(result.joi, human.joi, J, &per_frame);  // also rejects non-finite JOI
  S human_neck(0);
  for (int f = 0; f < F; ++f) human_neck += (human.joi.col(J * f) + human.joi.col(J * f + 3)).norm() / S(2 * F);
  require(human_neck > S(0), "viewer_html: the human's shoulders sit at its pelvis");
  const double overlay = double(base_to_neck_scale(model, human_neck));
  const double radius = options.volumes.radius_fraction * double(design::link_length_scale(model));

  kinematics::DataTpl<S> data(model);
  std::string hjs = "[", rjs = "[", tjs = "[", pjs = "[", cjs = "[";
  for (int f = 0; f < F; ++f) {
    // Human: neck, the 6 JOI. Robot: every joint anchor, the 6 JOI it reaches. (Both bases are the origin.)
    hjs += f ? ",[" : "[";
    detail::append_xyz(hjs, Vector3<S>(human.neck.col(f)), true);
    for (int k = 0; k < J; ++k) detail::append_xyz(hjs, Vector3<S>(human.joi.col(J * f + k)), false);
    hjs += "]";
    kinematics::fk(model, data, result.joints.col(f));
    rjs += f ? ",[" : "[";
    for (int j = 0; j < n; ++j) detail::append_xyz(rjs, Vector3<S>(data.anchor.col(j)), j == 0);
    for (int k = 0; k < J; ++k) detail::append_xyz(rjs, Vector3<S>(result.joi.col(J * f + k)), n + k == 0);
    rjs += "]";
    tjs += f ? ",[" : "[";
    for (int k = 0; k < J; ++k) detail::append_xyz(tjs, Vector3<S>(result.targets.col(J * f + k)), k == 0);
    tjs += "]";
    pjs += (f ? "," : "") + detail::page_number(double(per_frame[f]));
    const bool colliding = options.collision_frames.empty()
                               ? std::size_t(f) < result.clearance.size() && result.clearance[std::size_t(f)] < S(0)
                               : options.collision_frames[std::size_t(f)] != 0;
    if (colliding)
      cjs += (cjs.size() > 1 ? "," : "") + std::to_string(f);
  }
  hjs += "]", rjs += "]", tjs += "]", pjs += "]", cjs += "]";
  // Links: parent anchor → child anchor, carrier → JOI, coloured by side; in the page's point
  // indices (anchors 0..n-1, base n, JOI n+1..n+6).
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

  std::string page = detail::viewer_head();
  const std::string escaped = plot::escape(title);
  for (std::size_t at = page.find("TITLE"); at != std::string::npos; at = page.find("TITLE", at + escaped.size()))
    page.replace(at, 5, escaped);
  const double fps = human.frame_time > S(0) ? double(S(1) / human.frame_time) : 30.0;
  page += "const FPS=" + detail::page_number(fps) + ", H=" + hjs + ", R=" + rjs + ", L=" + links + ", T=" + tjs + ", PA=" + pjs +
          ", C=" + cjs + ", RS=" + detail::page_number(overlay) + ", RR=" + detail::page_number(radius) +
          ", NJ=" + std::to_string(n) + ";\n";
  page += detail::viewer_script();
  return page;
}

}  // namespace lego::report

// Compiled once (cmake/instances/) for programs built with LEGO_COMPILED_INSTANCES (pipeline/protocol.hpp).
#define LEGO_VIEWER_HTML_INSTANCES(prefix) prefix template std::string report::viewer_html(const kinematics::ModelTpl<double>&, const retarget::HumanMotionTpl<double>&, const retarget::RetargetResultTpl<double>&, const std::string&, const report::ViewerOptions&);
#ifdef LEGO_COMPILED_INSTANCES
namespace lego {
LEGO_VIEWER_HTML_INSTANCES(extern)
}  // namespace lego
#endif
