# A robot builder that does not exist.
robots:
  - {name: arm, builder: humanoid_uper_body}
