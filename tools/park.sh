#!/usr/bin/env bash
# Runs stopped mid-way, carried in the study to another sitting or machine (studies/paper/README.md):
# a box2d drive takes hours and its second pile longer, and a sweep's folder under runs/ stays on
# the machine that ran it.
#
#   bash tools/park.sh park   [--runs DIR] [--all-beds] [SWEEP_FILE...]   (`make park`)
#   bash tools/park.sh unpark [--runs DIR] [SWEEP_FILE...]              (`make reproduce` does it first)
#
# park: for each sweep file (default: those of scenarios/sweeps/ that name a `study:`) whose folder
# DIR/<sweep file's name>/ (DIR: runs) holds a run with a checkpoint, packs those runs and the beds
# they were driven into (--all-beds: every bed there, also one no run has begun in), without frames,
# pictures and particle files, into STUDY/parked.tar.xz; a sweep going on from another sweep's runs
# (`bed: {sweep: ...}`) carries too, as gone_on_from/OTHER/RUN/final.bed, each final.bed that a
# drive of its own not finished goes on from (a stopped one's run.yaml `bed:`, one not begun in its
# runs.csv's `bed` column, or carried by the archive before: gone_on_from below). A
# study whose sweep folder holds nothing to carry loses its parked.tar.xz. Commit the study folder.
# unpark: unpacks each STUDY/parked.tar.xz into DIR/<sweep file's name>/, each bed's and run's
# folder where that folder has none of its name and the study does not hold the run finished
# already; each carried final.bed into DIR/OTHER/RUN/, with the run's files from the other sweep's
# study where that folder is not there (the run it ends, finished); the sweep then takes the beds as
# made and resumes the runs from their checkpoints (a checkpoint knows its bed by the bed's bytes,
# not its path: docs/beds-and-resume.md).
set -euo pipefail
tmp="" work=$(mktemp -d)
trap 'rm -rf "$tmp" "$work"' EXIT
root=$(cd "$(dirname "$0")/.." && pwd)
action=${1:-}
case "$action" in park|unpark) shift ;; *) echo "park: park or unpark, then [--runs DIR] [SWEEP_FILE...]" >&2; exit 2 ;; esac
runs=runs all_beds=0
while [ $# -gt 0 ]; do
    case "$1" in
        --runs) runs=$2; shift 2 ;;
        --all-beds) all_beds=1; shift ;;
        *) break ;;
    esac
done
if [ $# -eq 0 ]; then set -- "$root"/scenarios/sweeps/*.yaml; fi

# the study folder a sweep file names (`study: PATH`, relative to the sweep file; PATH plain or in
# quotes, a comment after it), or nothing
study_of() {
    local path
    path=$(sed -n 's/^study:[[:space:]]*//p' "$1" | head -1 | sed -e 's/[[:space:]]\+#.*$//' -e 's/[[:space:]]*$//' \
        -e 's/^"\(.*\)"$/\1/' -e "s/^'\\(.*\\)'\$/\\1/")
    [ -n "$path" ] && (cd "$(dirname "$1")" && realpath -m "$path")
}

# the other sweep file a sweep file goes on from (`bed: {sweep: FILE, ...}`, or `sweep: FILE` indented
# under a `bed:` line), or nothing
other_sweep_of() {
    local file
    file=$(awk '/^bed:[[:space:]]*\{/ { if (match($0, /sweep:[[:space:]]*[^,}[:space:]]+/)) { v = substr($0, RSTART, RLENGTH); sub(/sweep:[[:space:]]*/, "", v); print v; exit } }
                /^bed:[[:space:]]*(#.*)?$/ { inbed = 1; next }
                inbed && /^[^[:space:]#]/ { inbed = 0 }
                inbed && /^[[:space:]]+sweep:/ { v = $0; sub(/^[[:space:]]+sweep:[[:space:]]*/, "", v); sub(/[[:space:]]+#.*$/, "", v); sub(/[[:space:]]*$/, "", v); print v; exit }' "$1" |
        sed -e 's/^"\(.*\)"$/\1/' -e "s/^'\\(.*\\)'\$/\\1/")
    [ -n "$file" ] && (cd "$(dirname "$1")" && realpath -m "$file")
}

# the final.beds (OTHER/RUN/final.bed, from DIR) of another sweep's runs that drives of sweep folder $1
# not finished there nor in study $2 go on from: runs.csv's `bed` "../OTHER/RUN/final.bed" where the
# folder has its runs.csv, the stopped runs' (arguments after $3) run.yaml `bed:`, and those the study's
# archive carried before (list $3) that runs.csv does not say are no more needed; each once
gone_on_from() {
    python3 - "$@" <<'PY'
import csv, os, re, sys
folder, study, old, stopped = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
def finished(run):
    try:
        return open(os.path.join(run, "exit_status")).read().strip() == "0"
    except OSError:
        return False
drives = {}   # final.bed -> the drives going on from it
listed = os.path.isfile(os.path.join(folder, "runs.csv"))
if listed:
    for row in csv.DictReader(open(os.path.join(folder, "runs.csv"))):
        bed = row.get("bed", "")
        if bed.startswith("../"):
            drives.setdefault(os.path.normpath(bed[3:]), []).append(row["folder"])
for run in stopped:
    try:
        text = open(os.path.join(folder, run, "run.yaml")).read()
    except OSError:
        continue
    m = re.search(r'^  bed: "(.*)"$', text, re.M)
    parts = m.group(1).split("/") if m else []
    if len(parts) >= 3 and parts[-1] == "final.bed" and parts[-3] != "beds":
        drives.setdefault("/".join(parts[-3:]), []).append(run)
for line in open(old):
    if line.strip() and (line.strip() in drives or not listed):
        drives.setdefault(line.strip(), [])
for bed, runs in sorted(drives.items()):
    if runs and all(finished(os.path.join(folder, r)) or finished(os.path.join(study, r)) for r in runs):
        continue
    print(bed)
PY
}

for sweep in "$@"; do
    [ -f "$sweep" ] || { echo "park: $sweep: no such sweep file" >&2; exit 2; }
    study=$(study_of "$sweep") || continue
    name=$(basename "$sweep" .yaml)
    dir=$runs/$name
    archive=$study/parked.tar.xz
    if [ "$action" = park ]; then
        stopped=()
        if [ -d "$dir" ]; then
            while IFS= read -r c; do stopped+=("$(basename "$(dirname "$(dirname "$c")")")"); done \
                < <(cd "$dir" && find . -mindepth 3 -maxdepth 3 -path "./*/state/checkpoint.txt" ! -path "./beds/*" | sort)
        fi
        # the final.beds its drives go on from: from this machine, or from the archive before
        gone=()
        rm -rf "$work/old" "$work/gone" && mkdir -p "$work/old" "$work/gone"
        if [ -f "$archive" ]; then tar -C "$work/old" -xJf "$archive" --wildcards 'gone_on_from/*' 2>/dev/null || true; fi
        (cd "$work/old" && find gone_on_from -name final.bed 2>/dev/null | sed 's|^gone_on_from/||' | sort) > "$work/old.txt" || true
        while IFS= read -r g; do
            from=$runs/$g
            [ -f "$from" ] || from=$work/old/gone_on_from/$g
            [ -f "$from" ] || continue
            mkdir -p "$work/gone/gone_on_from/$(dirname "$g")"
            cp -p "$from" "$work/gone/gone_on_from/$g"
            gone+=("$g")
        done < <(gone_on_from "$dir" "$study" "$work/old.txt" "${stopped[@]}")
        if [ ${#stopped[@]} -eq 0 ] && [ ${#gone[@]} -eq 0 ] && { [ $all_beds = 0 ] || [ ! -d "$dir/beds" ]; }; then
            if [ -f "$archive" ]; then rm "$archive"; echo "park: $name: nothing stopped, $archive removed"; fi
            continue
        fi
        # the bed folders: those the stopped runs name as their sample.bed (run.yaml), or all
        beds=()
        if [ $all_beds = 1 ] && [ -d "$dir/beds" ]; then
            while IFS= read -r b; do beds+=("$b"); done < <(cd "$dir" && find beds -mindepth 1 -maxdepth 1 -type d | sort)
        fi
        for run in "${stopped[@]}"; do
            b=$(sed -n 's|^  bed: ".*/\(beds/[^/]*\)/[^/]*"$|\1|p' "$dir/$run/run.yaml")
            if [ -n "$b" ] && [ -d "$dir/$b" ] && ! printf '%s\n' "${beds[@]}" | grep -qxF "$b"; then beds+=("$b"); fi
        done
        mkdir -p "$study"
        tmp=$(mktemp "$archive.XXXXXX")
        same=(--sort=name --mtime=@0 --owner=0 --group=0 --numeric-owner)
        # the frames and the particles a bed or a run writes are for looking at, not for going on
        tar -C "$dir" "${same[@]}" --exclude=frames --exclude=charts --exclude='*.png' --exclude='*.vt[up]' \
            --exclude=frames.pvd --exclude=particles_final.csv --exclude=final.bed -cf "$work/parked.tar" -T /dev/null "${beds[@]}" "${stopped[@]}"
        if [ ${#gone[@]} -gt 0 ]; then tar -C "$work/gone" "${same[@]}" -rf "$work/parked.tar" gone_on_from; fi
        xz -c "$work/parked.tar" > "$tmp"
        rm "$work/parked.tar"
        chmod 644 "$tmp"
        mv "$tmp" "$archive"
        tmp=""
        echo "park: $name: ${stopped[*]:-(no stopped run)}, ${beds[*]:-(no bed)}${gone[*]:+, gone on from ${gone[*]}} into $archive ($(du -k "$archive" | cut -f1) kB)"
    else
        [ -f "$archive" ] || continue
        mkdir -p "$dir"
        tmp=$(mktemp -d)
        tar -C "$tmp" -xJf "$archive"
        # whole folders, a bed's or a run's, each only where the sweep folder has none of that name
        for unit in $(cd "$tmp" && { find beds -mindepth 1 -maxdepth 1 2>/dev/null; find . -mindepth 1 -maxdepth 1 ! -name beds ! -name gone_on_from -printf '%f\n'; } | sort); do
            if [ -e "$dir/$unit" ]; then echo "park: $name: $dir/$unit is there already, left as it is"; continue; fi
            # a run the study holds finished is not taken back to resume
            if [ "$(cat "$study/$unit/exit_status" 2>/dev/null)" = 0 ]; then continue; fi
            mkdir -p "$(dirname "$dir/$unit")"
            cp -rp "$tmp/$unit" "$dir/$unit"
            echo "park: $name: $unit unpacked into $dir"
        done
        # the final.beds its drives go on from, each into the other sweep's run folder, that run's
        # files from the other sweep's study where the folder is not there
        for bed in $(cd "$tmp" && find gone_on_from -name final.bed 2>/dev/null | sort); do
            bed=${bed#gone_on_from/}
            run_dir=$runs/$(dirname "$bed")
            if [ -e "$runs/$bed" ]; then echo "park: $name: $runs/$bed is there already, left as it is"; continue; fi
            if [ ! -d "$run_dir" ]; then
                other_study=""
                if other=$(other_sweep_of "$sweep") && [ -f "$other" ]; then other_study=$(study_of "$other") || other_study=""; fi
                kept=$other_study/$(basename "$run_dir")
                if [ -z "$other_study" ] || [ "$(cat "$kept/exit_status" 2>/dev/null)" != 0 ]; then
                    echo "park: $name: $bed left out: its run is neither in $runs nor finished in the other sweep's study" >&2
                    continue
                fi
                mkdir -p "$(dirname "$run_dir")"
                cp -rp "$kept" "$run_dir"
            fi
            cp -p "$tmp/gone_on_from/$bed" "$runs/$bed"
            echo "park: $name: $bed unpacked into $runs"
        done
        rm -rf "$tmp"
        tmp=""
    fi
done
