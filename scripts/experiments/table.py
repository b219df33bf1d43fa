#!/usr/bin/env python3
"""Markdown tables of msecurve results for docs/error-measurement.md.

  table.py DIR [DIR...] [--ratio-spp R] [--base sobol] [--median]
      one row per sampler, one column per spp: the mean MSE over the seeds minus the
      reference's noise floor (summary.csv's mean_mse_minus_floor), or with --median the median
      MSE over the seeds (from curves.csv; no floor subtracted), and the ratio to --base at
      spp R (default: the middle spp). Several DIRs (e.g. a sweep and its film-wide/ part)
      are joined; a sampler already listed keeps its first DIR's row. --plot FILE.png: the
      rows as log-log curves (e.g. of medians, which msecurve's own plot does not draw).
  table.py DIR [DIR...] --labels A,B,... [--spp 1,16] [--median]
      side by side: one column per (DIR, spp), headed "A, spp" (experiment 7: light sets and
      references).
  table.py --splitting ROOT [--samplers a,b,c]
      experiment 5: rows (spp x splits, mode) from ROOT/split*-*/summary.csv, one column per
      sampler; with --plot FILE.png also MSE against splits per sampler (partitioned solid,
      independent dashed; matplotlib).
"""
import argparse
import csv
import os
import re
import statistics
import sys


def short(name):
    return name.replace('fpo-tiled:image=data/tilesets/', 'fpo-tiled ').replace('.tset', '')


def load(d, median):
    """{(sampler, spp): value}, samplers in order of appearance."""
    val, order = {}, []
    if median:
        seeds = {}
        for r in csv.DictReader(open(os.path.join(d, 'curves.csv'))):
            seeds.setdefault((r['sampler'], int(r['spp'])), []).append(float(r['mse']))
            if r['sampler'] not in order:
                order.append(r['sampler'])
        val = {k: statistics.median(v) for k, v in seeds.items()}
    else:
        for r in csv.DictReader(open(os.path.join(d, 'summary.csv'))):
            val[(r['sampler'], int(r['spp']))] = float(r['mean_mse_minus_floor'])
            if r['sampler'] not in order:
                order.append(r['sampler'])
    return val, order


def curves_table(args):
    val, order = {}, []
    for d in args.dirs:
        v, o = load(d, args.median)
        for s in o:
            if s in order:
                continue
            order.append(s)
            val.update({k: x for k, x in v.items() if k[0] == s})
    spps = sorted({k[1] for k in val})
    rs = args.ratio_spp if args.ratio_spp else spps[len(spps) // 2]
    print('| sampler | ' + ' | '.join(str(s) for s in spps) + f' | ratio to {args.base} at {rs} |')
    print('|' + '---|' * (len(spps) + 2))
    base = val.get((args.base, rs))
    for s in order:
        cells = ['%.3g' % val[(s, k)] if (s, k) in val else '' for k in spps]
        ratio = '%.2f' % (val[(s, rs)] / base) if base and (s, rs) in val else ''
        print(f'| {short(s)} | ' + ' | '.join(cells) + f' | {ratio} |')
    if args.plot:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 4.5), dpi=90)
        for k, s in enumerate(order):
            pts = [(x, val[(s, x)]) for x in spps if (s, x) in val and val[(s, x)] > 0]
            ax.plot([p[0] for p in pts], [p[1] for p in pts], marker='o', ms=3,
                    color=f'C{k % 10}', ls='-' if k < 10 else '--', label=short(s))
        ax.set_xscale('log', base=2)
        ax.set_yscale('log')
        ax.set_xticks(spps, [str(x) for x in spps])
        ax.set_xlabel('samples per pixel')
        ax.set_ylabel('median MSE over the seeds' if args.median else 'mean MSE - floor')
        ax.set_title(args.title or os.path.basename(os.path.normpath(args.dirs[0])))
        ax.grid(True, which='both', alpha=0.3)
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(args.plot)


def wide_table(args):
    labels = args.labels.split(',')
    if len(labels) != len(args.dirs):
        sys.exit('table.py: --labels needs one label per DIR')
    cols, order = [], []
    for label, d in zip(labels, args.dirs):
        v, o = load(d, args.median)
        order += [s for s in o if s not in order]
        spps = sorted({k[1] for k in v})
        if args.spp:
            spps = [k for k in spps if k in {int(x) for x in args.spp.split(',')}]
        cols += [(f'{label}, {k}', v, k) for k in spps]
    print('| sampler | ' + ' | '.join(c[0] for c in cols) + ' |')
    print('|' + '---|' * (len(cols) + 1))
    for s in order:
        cells = ['%.3g' % v[(s, k)] if (s, k) in v else '' for _, v, k in cols]
        print(f'| {short(s)} | ' + ' | '.join(cells) + ' |')


def splitting_table(args):
    rows, samplers = [], args.samplers.split(',') if args.samplers else None
    for name in os.listdir(args.splitting):
        m = re.fullmatch(r'split(\d+)-(\w+)', name)
        if m and os.path.isfile(os.path.join(args.splitting, name, 'summary.csv')):
            v, o = load(os.path.join(args.splitting, name), args.median)
            rows.append((int(m.group(1)), m.group(2), v, o))
    if not rows:
        sys.exit(f'table.py: {args.splitting}: no split*-*/summary.csv')
    rows.sort(key=lambda r: (r[0], r[1] != 'partition'))
    samplers = samplers or rows[0][3]
    print('| spp × splits | mode | ' + ' | '.join(samplers) + ' |')
    print('|' + '---|' * (len(samplers) + 2))
    for split, mode, v, _ in rows:
        spp = {k[1] for k in v}.pop()
        cells = ['%.3g' % v[(s, spp)] if (s, spp) in v else '' for s in samplers]
        print(f'| {spp} × {split} | {mode} | ' + ' | '.join(cells) + ' |')
    if args.plot:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 4.5), dpi=90)
        for k, s in enumerate(samplers):
            for mode, style in (('partition', '-'), ('independent', '--')):
                pts = sorted((split, v[(s, {q[1] for q in v}.pop())]) for split, m, v, _ in rows
                             if m == mode and (s, {q[1] for q in v}.pop()) in v)
                if pts:
                    ax.plot([p[0] for p in pts], [p[1] for p in pts], style, marker='o', ms=3,
                            color=f'C{k}', label=f'{s} ({mode})' if mode == 'partition' else None)
        ax.set_xscale('log', base=2)
        ax.set_yscale('log')
        ax.set_xticks([1, 2, 4, 8, 16], ['16x1', '8x2', '4x4', '2x8', '1x16'])
        ax.set_xlabel('spp x splits (16 combined samples); dashed: --split-mode independent')
        ax.set_ylabel('mean MSE - floor')
        ax.set_title('trajectory splitting: mean MSE over the seeds')
        ax.grid(True, which='both', alpha=0.3)
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(args.plot)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument('dirs', nargs='*')
    p.add_argument('--ratio-spp', type=int)
    p.add_argument('--base', default='sobol')
    p.add_argument('--median', action='store_true')
    p.add_argument('--splitting')
    p.add_argument('--samplers')
    p.add_argument('--plot')
    p.add_argument('--labels')
    p.add_argument('--title')
    p.add_argument('--spp')
    args = p.parse_args()
    if args.splitting:
        splitting_table(args)
    elif args.dirs and args.labels:
        wide_table(args)
    elif args.dirs:
        curves_table(args)
    else:
        p.error('give a DIR or --splitting ROOT')


if __name__ == '__main__':
    main()
