#!/usr/bin/env python3
r"""Shrinks a fuzz corpus below what `cargo fuzz cmin` keeps.

Usage, from fuzz/ (TARGET built by `cargo fuzz build -a`):

    mkdir /tmp/empty
    target/x86_64-unknown-linux-gnu/release/TARGET -merge=1 -use_counters=0 \
        -merge_control_file=/tmp/ctl /tmp/empty corpus/TARGET [MORE_INPUT_DIRS...]
    python3 shrink_corpus.py /tmp/ctl corpus/TARGET /tmp/new 150
    rm -r corpus/TARGET && mv /tmp/new corpus/TARGET

"""
# Greedy set cover over libFuzzer's merge control file (coverage edges, COV lines): keeps the
# hand-named files of the target's corpus, then adds the file covering the most uncovered edges
# until every edge is covered or CAP files are kept.
import sys, re, os, hashlib
ctl, corpus, out, cap = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
lines = open(ctl).read().split('\n')
n = int(lines[0]); files = lines[2:2+n]
cov = {i: set() for i in range(n)}
for l in lines[2+n:]:
    if l.startswith('COV '):
        parts = l.split(); cov[int(parts[1])] = set(parts[2:])
def is_named(f): return os.path.dirname(os.path.abspath(f)) == os.path.abspath(corpus) and not re.fullmatch(r'[0-9a-f]{40}', os.path.basename(f))
named = [i for i in range(n) if is_named(files[i])]
covered = set().union(set(), *(cov[i] for i in named)); keep = set(named)
allcov = set().union(*cov.values())
while covered != allcov and len(keep) < cap:
    best = max((i for i in cov if i not in keep), key=lambda i: (len(cov[i]-covered), -os.path.getsize(files[i])))
    keep.add(best); covered |= cov[best]
os.makedirs(out)
for i in keep:
    data = open(files[i],'rb').read()
    name = os.path.basename(files[i]) if i in named else hashlib.sha1(data).hexdigest()
    open(os.path.join(out, name),'wb').write(data)
print(f"{n} candidates, {len(allcov)} edges: kept {len(os.listdir(out))} files ({len(named)} named), {100*len(covered)/len(allcov):.1f}% of the edges")
