#!/usr/bin/python3
"""hexme_table.py DIR: the table of bench_hexme.sh from the reports in DIR (NAME_MODE.json of the
tool, NAME_MODE.judge.json of ../shared/tools/hexquality.py, NAME_MODE.rc: exit code, seconds)."""
import glob, json, os, sys

d = sys.argv[1]
rows = []
for rc in sorted(glob.glob(os.path.join(d, '*.rc'))):
    p = rc[:-3]
    name, mode = os.path.basename(p).rsplit('_', 1)
    code, secs = open(rc).read().split()
    tool = json.load(open(p + '.json')) if os.path.exists(p + '.json') else {}
    judge = json.load(open(p + '.judge.json')) if os.path.exists(p + '.judge.json') else {}
    b = tool.get('blocks', {})
    row = dict(model=name, mode=mode, exit=int(code), seconds=float(secs), tets=tool.get('num_tets'),
               method=b.get('method'), blocks=b.get('num_blocks'), hexes=b.get('num_hexes'))
    if judge:
        q, c = judge.get('quality', {}), judge.get('cad', {})
        row.update(valid=judge.get('valid_all_hex'), sj_min=q.get('sj_min'), sj_mean=q.get('sj_mean'),
                   vol=c.get('volume_rel_err'), surf=(c.get('surfaces', 0) - c.get('surfaces_uncovered', 0), c.get('surfaces')),
                   curves=(c.get('curves_sharp_preserved'), c.get('curves_sharp')),
                   corners=(c.get('corners_preserved'), c.get('corners')))
    else:
        msg = open(p + '.stderr').read().strip().splitlines() if os.path.exists(p + '.stderr') else []
        row['why'] = (msg[-1] if msg else '')[:90]
    rows.append(row)

def f(x, fmt):
    return '' if x is None else fmt.format(x)
def frac(t):
    return '' if not t or t[1] is None else f'{t[0]}/{t[1]}'

print('| model | size | tets | method | blocks | hexes | valid | SJ min | SJ mean | vol. err. | surfaces | sharp curves | corners | s |')
print('|---|---|---|---|---|---|---|---|---|---|---|---|---|---|')
for r in rows:
    if 'valid' in r:
        print(f"| {r['model']} | {r['mode']} | {r['tets']} | {r['method']} | {r['blocks']} | {r['hexes']} | "
              f"{'yes' if r['valid'] else 'NO'} | {f(r['sj_min'], '{:.3f}')} | {f(r['sj_mean'], '{:.3f}')} | "
              f"{f(r['vol'], '{:+.1e}')} | {frac(r['surf'])} | {frac(r['curves'])} | {frac(r['corners'])} | {r['seconds']:.0f} |")
    else:
        print(f"| {r['model']} | {r['mode']} | {r['tets'] or ''} | no mesh (exit {r['exit']}) | | | | | | | | | | "
              f"{r['seconds']:.0f} |  {r.get('why', '')}")
judged = [r for r in rows if 'valid' in r]
ok = [r for r in judged if r['valid'] and (r['sj_min'] or 0) >= 0.3 and r['vol'] is not None and abs(r['vol']) <= 0.02]
full = [r for r in judged if r['surf'][1] is not None and r['surf'][0] == r['surf'][1] and r['curves'][0] == r['curves'][1]]
print(f"\nruns {len(rows)}: valid hex mesh {sum(1 for r in judged if r['valid'])}, "
      f"SJ >= 0.3 and |vol. err.| <= 2% {len(ok)}, every surface and sharp curve kept {len(full)}")
