{
  "ankle_model": {"name": "json"}
}
