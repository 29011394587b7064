#!/usr/bin/env bash
# check_reader.sh PYTHON PACKAGE_DIR SCRATCH SOD_CASE
# pip-installs the reader from a copy of PACKAGE_DIR into a venv under SCRATCH (offline: no
# index, no build isolation) and runs check_reader.py with that venv against SOD_CASE.
set -euo pipefail
python=$1 package=$2 scratch=$3 case_dir=$4
rm -rf "$scratch" && mkdir -p "$scratch"
cp -r "$package" "$scratch/src" # pip builds in the source folder: keep the repository clean
"$python" -m venv --system-site-packages "$scratch/venv"
"$scratch/venv/bin/pip" install --quiet --no-index --no-build-isolation "$scratch/src"
cd "$scratch" # away from the repository, so only the installed package can be imported
"$scratch/venv/bin/python" "$(dirname "$(readlink -f "$0")")/check_reader.py" "$scratch/venv" "$case_dir"
