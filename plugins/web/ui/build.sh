#!/bin/sh
# Rebuilds the web view's committed static assets from ui/src, with the exact package versions of
# package-lock.json (npm registry needed; the result is committed so the page works offline):
#   static/pamor-view.js   src/main.js (the live view) with three.js, urdf-loader and uPlot, bundled and minified
#   static/pamor-study.js  src/study.js (the user-study page) with three.js and urdf-loader
#   static/uplot.css       uPlot's styles
#   static/LICENSES-js.txt the licences of everything bundled
set -eu
cd "$(dirname "$0")"
npm ci --no-audit --no-fund
field() { node -e "const p = JSON.parse(require('fs').readFileSync('node_modules/$1/package.json', 'utf8')); console.log(p['$2'] || '')"; }
./node_modules/.bin/esbuild src/main.js --bundle --minify --format=iife --target=es2020 --legal-comments=none \
  --banner:js="/* PAMoR live view (plugins/web/ui/src/main.js), bundled with three $(field three version), urdf-loader $(field urdf-loader version), uPlot $(field uplot version): licences in LICENSES-js.txt */" \
  --outfile=../static/pamor-view.js
./node_modules/.bin/esbuild src/study.js --bundle --minify --format=iife --target=es2020 --legal-comments=none \
  --banner:js="/* PAMoR user-study page (plugins/web/ui/src/study.js), bundled with three $(field three version), urdf-loader $(field urdf-loader version): licences in LICENSES-js.txt */" \
  --outfile=../static/pamor-study.js
cp node_modules/uplot/dist/uPlot.min.css ../static/uplot.css
{
  echo "The JavaScript bundled into pamor-view.js and uplot.css, and their licences."
  for p in three urdf-loader uplot; do
    echo
    echo "==== $p $(field $p version) ($(field $p license))"
    echo
    if [ -f node_modules/$p/LICENSE ]; then
      cat node_modules/$p/LICENSE
    else
      # urdf-loader's npm package ships no licence file: its package.json names Apache-2.0 and its
      # README the copyright holder; the licence's text is Debian's copy.
      sed -n '/Copyright/,/^$/p' node_modules/$p/README.md
      echo "Licensed under the Apache License, Version 2.0 (the package's package.json), whose text follows:"
      echo
      cat /usr/share/common-licenses/Apache-2.0
    fi
  done
} > ../static/LICENSES-js.txt
echo "built ../static/pamor-view.js ($(wc -c < ../static/pamor-view.js) bytes), ../static/pamor-study.js ($(wc -c < ../static/pamor-study.js) bytes)"
