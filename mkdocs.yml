site_name: ridesim
site_description: Full-vehicle ride simulation and axiomatic suspension design on MuJoCo
docs_dir: docs
strict: true
theme:
  name: material
  features: [navigation.sections, content.code.copy]
nav:
  - Home: index.md
  - Vehicle files: vehicle-files.md
  - Vehicle file reference: vehicle-file.md
  - Kinematics and SDFs: kinematics.md
  - The MuJoCo model: model.md
  - FE body: fe-body.md
  - Ride runs and roads: ride-runs.md
  - Tyre models: tyres.md
  - Tyre files: tyre-files.md
  - Road events: road-events.md
  - Time step: timestep.md
  - Force elements: force-elements.md
  - Linear ride analysis: linear-analysis.md
  - The rigid ring in the linear model: linear.md
  - Video: rendering.md
  - Video for a design review: video.md
  - Axiomatic design: design.md
  - Sweeps and studies: sweeps.md
  - Bad input: bad-input.md
  - Output files: outputs.md
  - Four-post rig: four-post.md
  - Seats: seats.md
  - Powertrain on its mounts: powertrain.md
  - Correlation with test data: correlation.md
  - Python API: api.md
  - API reference: reference.md
  - Conventions: conventions.md
  - Testing: testing.md
  - Code layout: code-layout.md
  - Benchmarks: benchmarks.md
markdown_extensions:
  - tables
  - admonition
  - toc:
      permalink: true
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [src]
          options:
            docstring_style: numpy
            show_source: false
            members_order: source
validation:
  links:
    not_found: warn
    anchors: warn
