# Builds the static site (npm run build: the release wasm, wasm-bindgen output, the fallback
# picture, brotli/gzip copies) and deploys dist/ to GitHub Pages.
name: Pages

on:
  push:
    branches: [main]
  workflow_dispatch:

permissions:
  contents: read
  pages: write
  id-token: write

concurrency:
  group: pages
  cancel-in-progress: false

jobs:
  build:
    runs-on: ubuntu-latest
    steps:
      - uses: actions/checkout@v4

      # The workspace needs Rust 1.95 or newer; the runner's rustup brings the current stable.
      - name: Rust
        run: |
          rustup update stable --no-self-update
          rustup default stable
          rustc --version

      # Cargo's downloads and build, and the wasm-bindgen CLI that npm run build installs
      # into .tools/ (pinned to Cargo.lock, so the key changes when the version does).
      - uses: actions/cache@v4
        with:
          path: |
            ~/.cargo/registry
            ~/.cargo/git
            target
            .tools
          key: site-${{ runner.os }}-${{ hashFiles('Cargo.lock') }}
          restore-keys: site-${{ runner.os }}-

      - name: Build
        run: npm ci && npm run build

      - uses: actions/upload-pages-artifact@v3
        with:
          path: dist

  deploy:
    needs: build
    runs-on: ubuntu-latest
    environment:
      name: github-pages
      url: ${{ steps.deployment.outputs.page_url }}
    steps:
      - id: deployment
        uses: actions/deploy-pages@v4
