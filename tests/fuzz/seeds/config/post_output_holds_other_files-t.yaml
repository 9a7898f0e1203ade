report: effective-table
