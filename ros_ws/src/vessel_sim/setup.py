import os
from glob import glob

from setuptools import find_packages, setup

package_name = 'vessel_sim'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    package_data={package_name: ['dds/*.xml']},
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        (os.path.join('share', package_name, 'params'), glob('params/*.yaml')),
        (os.path.join('share', package_name, 'scenarios'), glob('scenarios/*.yaml')),
        (os.path.join('share', package_name, 'campaigns'), glob('campaigns/*.yaml')),
        (os.path.join('share', package_name, 'layouts'), glob('layouts/*.json')),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    description='Vessel models, sensors, plant, recorder and player of the marine vessel emulator',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'plant = vessel_sim.nodes.plant:main',
            'recorder = vessel_sim.nodes.recorder:main',
            'player = vessel_sim.nodes.player:main',
            'manoeuvre = vessel_sim.nodes.manoeuvre:main',
            'container = vessel_sim.nodes.container:main',
        ],
        # each executable's Law, loaded without rclpy (vessel_sim/runtime/law.py law_class)
        'vessel_sim.laws': [
            'manoeuvre = vessel_sim.runtime.manoeuvre_driver:ManoeuvreDriver',
        ],
    },
)
