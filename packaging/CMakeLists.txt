# Packaging (filled in below)
