#!/usr/bin/env python3
"""Speed against error of `granshear relax` on the thesis case (docs/PERFORMANCE.md).

Usage: bench/relax.py RUN_DIR [OUT_DIR]  (RUN_DIR: a thesis-shear run to t >= 3000, e.g.
`granshear run scenes/thesis-shear.toml --time 3000 --out RUN_DIR`). Runs the relaxation from the
run's t = 100 profiles to t = 5000 (printed coefficients, which do not stop at close packing) with
each integrator, dt and grid, and prints the wall time and the largest difference in nu at the
end from a time reference (RK4, dt = 0.0025, same grid) and a space reference (720 cells).
"""
import subprocess, time, csv, sys
import os
B=os.environ.get('GRANSHEAR', 'target/release/granshear')
RUN=sys.argv[1] if len(sys.argv) > 1 else 'out/thesis-shear'
OUT=sys.argv[2] if len(sys.argv) > 2 else 'out/relax-bench'
os.makedirs(OUT, exist_ok=True)
base=['relax','--from',RUN,'--t-start','100','--time','4900','--coefficients','printed','--e-bare','0.8854','--every','100','--force']
def run(tag, extra):
    out=os.path.join(OUT, tag)
    t=time.time(); r=subprocess.run([B]+base+['--out',out]+extra,capture_output=True,text=True); el=time.time()-t
    summ=[l for l in r.stdout.splitlines() if 'integrated' in l]
    rows=[x for x in csv.reader(l for l in open(out+'/relax.csv') if not l.startswith('#'))][1:]
    last=[(float(x[1]),float(x[2])) for x in rows if abs(float(x[0])-4900)<1e-6]
    return el, summ[0] if summ else r.stderr[-200:], last
def interp(ref, y):
    ys=[a for a,_ in ref]; vs=[b for _,b in ref]
    import bisect
    j=bisect.bisect_left(ys,y)
    if j<=0: return vs[0]
    if j>=len(ys): return vs[-1]
    f=(y-ys[j-1])/(ys[j]-ys[j-1]); return vs[j-1]*(1-f)+vs[j]*f
cases=[('ref-rk4-0.0025-180',['--integrator','rk4','--dt','0.0025']),
       ('ref-rkc-720',['--cells','720']),
       ('rk4-0.01-180',['--integrator','rk4','--dt','0.01']),
       ('rk4-0.02-180',['--integrator','rk4','--dt','0.02']),
       ('rkc-auto-180',[]),
       ('rkc-0.5-180',['--dt','0.5']),
       ('rkc-0.2-180',['--dt','0.2']),
       ('rkc-auto-90',['--cells','90']),
       ('rkc-auto-360',['--cells','360'])]
res={}
for tag,extra in cases:
    res[tag]=run(tag,extra); print(tag, '%.2f s'%res[tag][0], res[tag][1], flush=True)
for tag,_ in cases[2:]:
    el,s,last=res[tag]
    rt=res['ref-rk4-0.0025-180'][2]; rs=res['ref-rkc-720'][2]
    et = max(abs(v-interp(rt,y)) for y,v in last) if len(last)==180 else float('nan')
    es = max(abs(v-interp(rs,y)) for y,v in last)
    print('%s: %.2f s; max |nu - nu_ref(time, 180 cells, RK4 dt 0.0025)| = %.3e; max |nu - nu(720 cells)| = %.3e'%(tag,el,et,es))
