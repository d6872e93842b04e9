// The viewer page's HTML, CSS and script (three.js r111 API: THREE.*BufferGeometry,
// THREE.OrbitControls from examples/js). view_page.cpp fills the @...@ slots.
#include "experiment/view_internal.hpp"

namespace selfmodel::view_detail {

// The script's one immediately-invoked function (about 127 lines) is the page's module scope,
// not one job: it reads top to bottom as scene, lanes, ground, link geometry, actors, controls
// and the animation loop, and every job in it is a named function of under 20 lines (place,
// sideView, drawCurve, info, report, show, tick, ...). Splitting the scope itself would only
// thread the shared scene, camera and state through extra parameters.
const char* const kPageTemplate = R"SMVIEW(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<title>@TITLE@</title>
<style>
html,body{margin:0;height:100%;font:13px sans-serif;background:#f4f6f8;color:#222}
body{display:flex;flex-direction:column}
#head{padding:4px 8px;font-weight:bold}
#view{flex:1;min-height:200px;position:relative;overflow:hidden}
#view canvas{display:block}
#bar{display:flex;gap:6px;align-items:center;padding:4px 8px}
#timeline{flex:1}
#curve{height:70px;width:100%;display:block}
#info{padding:2px 8px;white-space:pre;font-family:monospace;font-size:12px;height:64px;overflow:auto}
#state{display:none}
</style></head><body>
<div id="head">@TITLE@</div>
<div id="view"></div>
<div id="bar"><button id="play">play</button>
<label>speed <select id="speed"><option>0.25</option><option>0.5</option><option selected>1</option><option>2</option><option>4</option></select></label>
<label>episode <select id="episode"></select></label>
<label><input type="checkbox" id="follow" checked>follow</label>
<button id="side">side view</button>
<input type="range" id="timeline" min="0" max="0" value="0"><span id="step"></span></div>
<canvas id="curve"></canvas>
<div id="info"></div>
<pre id="state">{}</pre>
<script>var SELFMODEL_ERRORS=[];window.addEventListener('error',function(e){SELFMODEL_ERRORS.push(String(e.message));});
(function(){var c=console.error;console.error=function(){SELFMODEL_ERRORS.push(Array.prototype.join.call(arguments,' '));c.apply(console,arguments);};})();</script>
<script>@THREE@</script>
<script>@ORBIT@</script>
<script type="application/json" id="view-data">@DATA@</script>
<script>
(function(){
'use strict';
var D=JSON.parse(document.getElementById('view-data').textContent);
var H={};location.hash.replace(/^#/,'').split('&').forEach(function(kv){var p=kv.split('=');if(p[0])H[p[0]]=p[1];});
var COLORS=[0xe07020,0x2a6fdb,0x2ca050,0xa040c0,0x888820];
var view=document.getElementById('view');
var renderer=new THREE.WebGLRenderer({antialias:true,preserveDrawingBuffer:true});
renderer.setPixelRatio(window.devicePixelRatio||1);
view.appendChild(renderer.domElement);
var scene=new THREE.Scene();scene.background=new THREE.Color(0xe8eef3);
var camera=new THREE.PerspectiveCamera(45,1,0.01,1000);camera.up.set(0,0,1);
var controls=new THREE.OrbitControls(camera,renderer.domElement);
scene.add(new THREE.HemisphereLight(0xffffff,0x808080,0.8));
var sun=new THREE.DirectionalLight(0xffffff,0.55);sun.position.set(3,-6,10);scene.add(sun);
// Lanes: groups side by side along y.
var groups=0;D.tracks.forEach(function(t){groups=Math.max(groups,t.group+1);});
var lo=[1e9,1e9,1e9],hi=[-1e9,-1e9,-1e9];
D.tracks.forEach(function(t){t.poses.forEach(function(f){for(var l=0;l<f.length;l+=7)for(var k=0;k<3;++k){lo[k]=Math.min(lo[k],f[l+k]);hi[k]=Math.max(hi[k],f[l+k]);}});});
if(!D.tracks.length){lo=[-1,-1,0];hi=[1,1,1];}
var lane=Math.max(1.0,Math.min(hi[1]-lo[1],4)+1.0);
function laneY(g){return groups>1?g*lane:0;}
// Ground with a 1 m grid and distance marks along x.
var gx0=Math.floor(lo[0])-2,gx1=Math.ceil(hi[0])+2,gy0=Math.floor(lo[1])-2,gy1=Math.ceil(hi[1]+laneY(groups-1))+2;
var gs=Math.max(gx1-gx0,gy1-gy0);
var ground=new THREE.Mesh(new THREE.PlaneBufferGeometry(gs,gs),new THREE.MeshLambertMaterial({color:0xd4d8dc}));
ground.position.set((gx0+gx1)/2,(gy0+gy1)/2,-0.002);scene.add(ground);
var grid=new THREE.GridHelper(gs,gs,0x8a9096,0xa9afb5);grid.rotation.x=Math.PI/2;grid.position.set((gx0+gx1)/2,(gy0+gy1)/2,0);scene.add(grid);
function mark(text,x,y){var c=document.createElement('canvas');c.width=128;c.height=64;var g=c.getContext('2d');g.fillStyle='#445';g.font='40px sans-serif';g.textAlign='center';g.fillText(text,64,46);
var s=new THREE.Sprite(new THREE.SpriteMaterial({map:new THREE.CanvasTexture(c),depthWrite:false}));s.scale.set(0.5,0.25,1);s.position.set(x,y,0.02);scene.add(s);}
for(var x=Math.ceil(gx0);x<=gx1;++x)mark(x+' m',x,gy0+1.5);
// Link geometry from the collision shapes.
function shapeGeometries(s){
  var out=[];
  if(s.k==='box')out.push(new THREE.BoxBufferGeometry(2*s.h[0],2*s.h[1],2*s.h[2]));
  else if(s.k==='sphere')out.push(new THREE.SphereBufferGeometry(s.r,20,14));
  else if(s.k==='cylinder'||s.k==='capsule'){var c=new THREE.CylinderBufferGeometry(s.r,s.r,s.l,20);c.rotateX(Math.PI/2);out.push(c);
    if(s.k==='capsule')[-0.5,0.5].forEach(function(e){var b=new THREE.SphereBufferGeometry(s.r,16,10);b.translate(0,0,e*s.l);out.push(b);});}
  else if(s.k==='mesh'){var g=new THREE.BufferGeometry();g.setAttribute('position',new THREE.Float32BufferAttribute(s.v,3));g.setIndex(s.f);g.computeVertexNormals();out.push(g);}
  return out;
}
var linkGeo=D.shapes.map(function(list){var gs=[];list.forEach(function(s){shapeGeometries(s).forEach(function(g){gs.push({g:g,p:s.p,q:s.q});});});return gs;});
var meshes=0,linksDrawn=0;
var actors=D.tracks.map(function(t){
  var color=COLORS[t.group%COLORS.length];
  var mat=t.imagined?new THREE.MeshLambertMaterial({color:0x40b8e8,transparent:true,opacity:0.35,depthWrite:false})
                    :new THREE.MeshLambertMaterial({color:color});
  var links=linkGeo.map(function(gs){var g=new THREE.Group();gs.forEach(function(e){var m=new THREE.Mesh(e.g,mat);m.position.set(e.p[0],e.p[1],e.p[2]);m.quaternion.set(e.q[0],e.q[1],e.q[2],e.q[3]);g.add(m);});scene.add(g);return g;});
  return {t:t,links:links};
});
var sel=document.getElementById('episode');var episodes=0;D.tracks.forEach(function(t){episodes=Math.max(episodes,t.episode+1);});
for(var e=0;e<episodes;++e){var o=document.createElement('option');o.value=e;o.textContent=e;sel.appendChild(o);}
var st={frame:0,playing:false,speed:1,episode:Math.min(+(H.e||0),Math.max(episodes-1,0)),follow:H.follow!=='0',acc:0};
sel.value=st.episode;
function visible(){return actors.filter(function(a){return a.t.episode===st.episode;});}
function frames(){var n=1;visible().forEach(function(a){n=Math.max(n,a.t.poses.length);});return n;}
var tl=document.getElementById('timeline');
function baseOf(a,k){var p=a.t.torso[Math.min(k,a.t.torso.length-1)];return new THREE.Vector3(p[0],p[1]+laneY(a.t.group),p[2]);}
var lastTarget=null;
function place(){
  var k=st.frame;meshes=0;linksDrawn=0;
  actors.forEach(function(a){var show=a.t.episode===st.episode;var f=a.t.poses[Math.min(k,a.t.poses.length-1)];
    a.links.forEach(function(g,l){g.visible=show&&g.children.length>0;if(!g.visible)return;linksDrawn++;meshes+=g.children.length;
      g.position.set(f[7*l],f[7*l+1]+laneY(a.t.group),f[7*l+2]);g.quaternion.set(f[7*l+3],f[7*l+4],f[7*l+5],f[7*l+6]);});});
  var v=visible();
  if(st.follow&&v.length){var tgt=baseOf(v[0],k);if(lastTarget)camera.position.add(tgt.clone().sub(lastTarget));controls.target.copy(tgt);lastTarget=tgt;}
  controls.update();
}
function sideView(){
  var v=visible();var a=[1e9,1e9,1e9],b=[-1e9,-1e9,-1e9];
  v.forEach(function(x){x.t.poses.forEach(function(f){for(var l=0;l<f.length;l+=7){var y=f[l+1]+laneY(x.t.group);var p=[f[l],y,f[l+2]];for(var k=0;k<3;++k){a[k]=Math.min(a[k],p[k]);b[k]=Math.max(b[k],p[k]);}}});});
  if(!v.length){a=[-1,-1,0];b=[1,1,1];}
  var c=new THREE.Vector3((a[0]+b[0])/2,(a[1]+b[1])/2,Math.max((a[2]+b[2])/2,0.3));
  var w=Math.max(b[0]-a[0],b[2]-a[2],1.0)+1.0;var d=0.5*w/Math.tan(camera.fov*Math.PI/360)*Math.max(1,1/camera.aspect)+0.5*(b[1]-a[1]);
  camera.position.set(c.x,c.y-d-0.5,c.z+0.1*d);controls.target.copy(c);lastTarget=null;controls.update();
}
function orbitView(){var v=visible();var t=v.length?baseOf(v[0],st.frame):new THREE.Vector3(0,0,0.5);camera.position.set(t.x-2.0,t.y-3.0,t.z+1.5);controls.target.copy(t);lastTarget=t;controls.update();}
var curve=document.getElementById('curve');
function drawCurve(){
  var w=curve.clientWidth,h=curve.clientHeight;curve.width=w;curve.height=h;var g=curve.getContext('2d');g.clearRect(0,0,w,h);
  var n=frames();var ghosts=visible().filter(function(a){return a.t.imagined&&a.t.error;});
  var m=0;ghosts.forEach(function(a){a.t.error.forEach(function(e){if(e!==null&&isFinite(e))m=Math.max(m,e);});});
  g.fillStyle='#555';g.font='11px sans-serif';
  if(!ghosts.length){g.fillText('no imagined episode: no error curve',8,16);}
  else{g.fillText('open-loop error (max '+m.toFixed(3)+')',8,12);
    ghosts.forEach(function(a){g.strokeStyle='#1f8fc8';g.beginPath();var s=false;a.t.error.forEach(function(e,i){if(e===null)return;var x=i/Math.max(n-1,1)*w,y=h-4-(m>0?e/m:0)*(h-18);if(!s){g.moveTo(x,y);s=true;}else g.lineTo(x,y);});g.stroke();});}
  g.strokeStyle='#d02020';var cx=st.frame/Math.max(n-1,1)*w;g.beginPath();g.moveTo(cx,0);g.lineTo(cx,h);g.stroke();
}
function info(){
  var k=st.frame,lines=[];
  visible().forEach(function(a){var t=a.t,i=Math.min(k,t.poses.length-1);var feet=[];
    if(t.contacts.length)D.feet.forEach(function(f,j){if(t.contacts[j][i]>0.5)feet.push(f);});
    var s=(t.imagined?'imagined ':'real     ')+t.label+'  return '+t.returns[i].toFixed(3)+(t.contacts.length?'  contacts ['+feet.join(' ')+']':'');
    if(t.imagined&&t.error&&t.error[i]!==null)s+='  open-loop error '+t.error[i].toFixed(3);
    if(i<k)s+='  (ended at step '+i+')';lines.push(s);});
  document.getElementById('info').textContent=lines.join('\n');
  document.getElementById('step').textContent='step '+k+' / '+(frames()-1)+'  t = '+(k*D.dt).toFixed(3)+' s';
}
function report(){
  var w=renderer.domElement.clientWidth,h=renderer.domElement.clientHeight,r=renderer.domElement.getBoundingClientRect();
  var base=visible().map(function(a){var p=baseOf(a,st.frame).project(camera);return [r.left+(p.x+1)/2*w,r.top+(1-p.y)/2*h];});
  document.getElementById('state').textContent=JSON.stringify({ready:true,frame:st.frame,frames:frames(),episode:st.episode,
    tracks_shown:visible().length,links_drawn:linksDrawn,meshes:meshes,base_screen:base,errors:SELFMODEL_ERRORS});
}
var fixed=H.size?H.size.split('x').map(Number):null;
if(fixed){view.style.flex='none';view.style.width=fixed[0]+'px';view.style.height=fixed[1]+'px';}
function resize(){var w=view.clientWidth,h=view.clientHeight;renderer.setSize(w,h);camera.aspect=w/Math.max(h,1);camera.updateProjectionMatrix();}
function fit(){var w=view.clientWidth,h=view.clientHeight,c=renderer.domElement;if(c.clientWidth!==w||c.clientHeight!==h)resize();}
function show(k){fit();st.frame=Math.max(0,Math.min(k,frames()-1));tl.max=frames()-1;tl.value=st.frame;place();renderer.render(scene,camera);info();drawCurve();report();}
tl.addEventListener('input',function(){st.playing=false;play.textContent='play';show(+tl.value);});
var play=document.getElementById('play');play.addEventListener('click',function(){st.playing=!st.playing;play.textContent=st.playing?'pause':'play';if(st.frame>=frames()-1)show(0);});
document.getElementById('speed').addEventListener('change',function(e){st.speed=+e.target.value;});
sel.addEventListener('change',function(){st.episode=+sel.value;orbitView();show(st.frame);});
var fol=document.getElementById('follow');fol.checked=st.follow;fol.addEventListener('change',function(){st.follow=fol.checked;lastTarget=null;show(st.frame);});
document.getElementById('side').addEventListener('click',function(){st.follow=false;fol.checked=false;sideView();show(st.frame);});
window.addEventListener('resize',function(){resize();show(st.frame);});
resize();
st.frame=Math.max(0,Math.min(+(H.t||0),frames()-1));
if(H.view==='side'){st.follow=false;fol.checked=false;sideView();}else orbitView();
show(st.frame);
var last=null;
function tick(now){
  if(st.playing&&last!==null){st.acc+=(now-last)/1000*st.speed/D.dt;var n=Math.floor(st.acc);if(n>0){st.acc-=n;var k=st.frame+n;if(k>=frames()-1){k=frames()-1;st.playing=false;play.textContent='play';}show(k);}}
  else renderer.render(scene,camera);
  last=now;requestAnimationFrame(tick);
}
requestAnimationFrame(tick);
})();
</script></body></html>
)SMVIEW";

}  // namespace selfmodel::view_detail
