"""The paper's published data (tables of 'Ride Comfort Evaluation and Suspension Design Using Axiomatic Design')."""
