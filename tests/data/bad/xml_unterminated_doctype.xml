<!DOCTYPE robot [
<!ELEMENT robot ANY>
