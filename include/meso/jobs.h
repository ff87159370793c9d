// meso's public API: one call per command (the bake included), and batch manifests run as shards.
// Part of <meso/meso.h>; the headers it includes are the contract of this module, the module's
// other headers are private to meso.
#pragma once

#include <meso/jobs/job.h>
#include <meso/jobs/bake_job.h>
#include <meso/jobs/tangents_job.h>
#include <meso/jobs/height_to_normal_job.h>
#include <meso/jobs/normal_to_height_job.h>
#include <meso/jobs/convert_job.h>
#include <meso/jobs/mips_job.h>
#include <meso/jobs/option_names.h>
#include <meso/jobs/batch_manifest.h>
#include <meso/jobs/batch.h>
